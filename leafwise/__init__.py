"""leafwise: manipulation tasks as a language, compiled to a constraint graph and planned by a constrained RRT.

The public API (leafwise/api.py): `compile_task`, `plan`, `plan_file`, `write_plan`, `read_plan`,
`verify_plan`, and the errors (leafwise/errors.py). The API's names load on first use, so that importing
`leafwise.errors` (which every layer does) costs nothing.
"""

from leafwise.errors import (
    CompileError,
    LeafwiseError,
    PlanFileError,
    RuntimeFault,
    UsageError,
    UserError,
)

_API = (
    "CompiledTask",
    "PlanResult",
    "compile_task",
    "plan",
    "plan_file",
    "read_plan",
    "verify_plan",
    "write_plan",
)

__all__ = [*_API, "CompileError", "LeafwiseError", "PlanFileError", "RuntimeFault", "UsageError", "UserError"]


def __getattr__(name: str):
    if name in _API:
        from leafwise import api

        return getattr(api, name)
    raise AttributeError(f"module 'leafwise' has no attribute {name!r}")
