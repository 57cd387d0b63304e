"""The constraint interface: f(q) of `dim` rows against a right-hand side, with its Jacobian on the tangent
space, evaluated on a `Kinematics` shared by every constraint at one configuration."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from ..model.forest import Forest


class Kinematics:
    """Forward kinematics and frame Jacobians of one configuration, computed once for every constraint: on the
    model's forest (model/forest.py), a large model tree by tree, each tree when a constraint first reads one
    of its frames (no pinocchio Data of a composite, whose size grows as nv³), a small one whole, as one
    Data. `forest`: the model's, shared (a scene's), else made."""

    def __init__(self, model: pin.Model, forest: Forest | None = None):
        self.model = model
        self.forest = forest if forest is not None else Forest(model)
        self.data = self.forest.data()
        # the reads bound once (no Python call between a constraint and pinocchio when the model is unsplit)
        self.placement = self.data.frame_placement
        self.local_jacobian = self.data.local_jacobian
        self.q: np.ndarray | None = None
        self._jacobians = False
        self.memo: dict = {}

    def update(self, q: np.ndarray, jacobians: bool) -> None:
        self.data.update(q, jacobians)
        self.q, self._jacobians = q, jacobians
        self.memo: dict = {}  # results shared by constraints at this configuration (a placement and its complement)

    def placement(self, frame: int) -> pin.SE3:
        """The world placement of `frame` (bound to the forest's read in __init__)."""
        return self.data.frame_placement(frame)

    def local_jacobian(self, frame: int) -> np.ndarray:
        """Body Jacobian (6, nv) of `frame`: [linear; angular] velocity in the frame itself (bound likewise)."""
        return self.data.local_jacobian(frame)


class Constraint(ABC):
    """f(q) of `dim` rows. Fixed constraints hold `rhs`; leaf-parameterised ones read it from a configuration."""

    name: str
    dim: int
    leaf: bool = False
    angular_rows: tuple[int, ...] = ()  # rows compared modulo 2*pi

    def __init__(self, name: str, leaf: bool = False, rhs: Sequence[float] | None = None):
        self.name = name
        self.leaf = leaf
        self.rhs = np.zeros(self.dim) if rhs is None else np.asarray(rhs, dtype=float)

    @abstractmethod
    def value(self, kin: Kinematics) -> np.ndarray:
        """f(q), shape (dim,)."""

    @abstractmethod
    def jacobian(self, kin: Kinematics) -> np.ndarray:
        """df/dq on the tangent space, shape (dim, nv)."""

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        """Both at once; subclasses share the work between them."""
        return self.value(kin), self.jacobian(kin)

    @property
    def rest(self) -> tuple[int, int] | None:
        """(object frame, surface frame) when the constraint keeps an object resting where it lies on a
        surface (a placement's leaf), else None."""
        return None

    @property
    def locked_q(self) -> slice | None:
        """The configuration coordinates the constraint fixes for the whole task (a joint the task locks),
        else None."""
        return None

    def error(self, value: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        e = value - rhs
        for r in self.angular_rows:
            e[r] = (e[r] + np.pi) % (2 * np.pi) - np.pi
        return e

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r}{', leaf' if self.leaf else ''})"
