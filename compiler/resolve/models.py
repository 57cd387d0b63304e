"""The task's models as one kinematic model (the runtime's composite, without geometry): the names a task
may use of them, each lookup raising the located error of a name that is not there."""

from __future__ import annotations

from leafwise.errors import ModelFileError
from leafwise.runtime.model.scene import FrameSpec, ModelSpec, Scene

from ..affordances.loader import LoadedAffordance, check_names
from ..affordances.models import Robot
from ..affordances.packages import package_dirs
from ..errors import CompileError, Span, model_file_error, names_hint, part_span
from ..parse import syntax as st


def kinematics(specs, frames, loaded: dict[str, LoadedAffordance], scene_span: Span | None) -> Scene:
    """The composite kinematic model of `specs` with the operational `frames`; a frame or link an
    affordance file names but its model lacks is reported at the file."""
    try:
        return Scene(specs, package_dirs(), frames, visuals=False, geometry=False)
    except ModelFileError as err:
        owner = next((item for item in loaded.values() if str(item.urdf) == err.path), None)
        raise model_file_error(err, owner.span("urdf") if owner else scene_span) from err
    except KeyError as err:  # a frame's parent missing: check_names reports it with a span below
        scene = Scene(specs, package_dirs(), visuals=False, geometry=False)
        for name, item in loaded.items():
            check_names(item, scene.model, f"{name}/")
        raise CompileError(f"unknown frame {err}", None) from err
    except (ValueError, RuntimeError) as err:
        raise CompileError(f"cannot load the scene's models: {err}", scene_span) from err


class Models:
    """Name lookups in the kinematic model of `specs` (see `kinematics`), by the model names of `loaded`."""

    def __init__(
        self,
        specs: tuple[ModelSpec, ...],
        frames: tuple[FrameSpec, ...],
        loaded: dict[str, LoadedAffordance],
        scene_span: Span | None,
    ):
        self.loaded = loaded
        self.scene = kinematics(specs, frames, loaded, scene_span)
        self.model = self.scene.model
        for name, item in loaded.items():
            check_names(item, self.model, f"{name}/")

    def joints_of(self, model: str) -> list[str]:
        """The joints of `model`, unprefixed, in configuration order."""
        return [j[len(model) + 1 :] for j, *_ in self.scene.joints() if j.startswith(f"{model}/")]

    def joint(self, name: st.Name) -> int:
        """The joint id of `<model>.<joint>`."""
        model_name, *rest = name.parts
        if model_name not in self.loaded:
            raise CompileError(
                f"unknown model {model_name!r}",
                part_span(name, 0),
                names_hint("model", model_name, self.loaded),
            )
        joints = self.joints_of(model_name)
        if not rest:
            raise CompileError(
                f"{model_name!r} is a model, not a joint",
                name.span,
                f"write `{model_name}.<joint> = value`; joints are: {', '.join(joints) or 'none'}",
            )
        if f"{model_name}/{'.'.join(rest)}" not in [j for j, *_ in self.scene.joints()]:
            raise CompileError(
                f"model {model_name!r} has no joint {'.'.join(rest)!r}",
                name.span,
                names_hint("joint", ".".join(rest), joints),
            )
        return self.scene.joint_id(f"{model_name}/{'.'.join(rest)}")

    def robot(self, name: st.Name) -> LoadedAffordance:
        """The loaded affordance of the robot `name`."""
        loaded = self.loaded.get(name.text)
        if loaded is None or not isinstance(loaded.affordance, Robot):
            robots = [n for n, v in self.loaded.items() if isinstance(v.affordance, Robot)]
            message = (
                f"unknown robot {name.text!r}"
                if loaded is None
                else f"{name.text!r} is an {loaded.affordance.kind}, not a robot"
            )
            raise CompileError(message, name.span, names_hint("robot", name.text, robots))
        return loaded

    def frame(self, robot: str, name: str, key: tuple) -> str | None:
        """The prefixed name of frame `name` of `robot` (None: the world), which the affordance file names
        at `key`."""
        if name == "world":
            return None
        frames = [f.name[len(robot) + 1 :] for f in self.model.frames if f.name.startswith(f"{robot}/")]
        if name not in frames:
            raise CompileError(
                f"robot {robot!r} has no frame {name!r}",
                self.loaded[robot].span(*key),
                names_hint("frame", name, frames),
            )
        return f"{robot}/{name}"
