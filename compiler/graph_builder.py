"""Resolved task → constraint graph: states for grasp assignments, loops, grasp/release chains through waypoints."""

from __future__ import annotations

from dataclasses import dataclass
from itertools import chain, product

from leafwise.runtime.graph import ConstraintGraph, Edge, State, Transition
from leafwise.runtime.model.scene import Scene

from .errors import CompileError, names_hint
from .projectors import ProjectorFactory
from .resolved import GraphSpec, HandleInfo

Assignment = tuple[tuple[str, str], ...]  # (gripper, handle) pairs in gripper order


@dataclass(frozen=True)
class Mode:
    """A main state's discrete content: who holds what, and which surface each resting object is on."""

    grasps: Assignment
    rests: tuple[tuple[str, str], ...]  # (free-flying object, surface) for the objects not held


def enumerate_assignments(spec: GraphSpec) -> list[Assignment]:
    """Every assignment of handles to grippers the rules allow: a gripper holds at most one handle and a
    handle is held by at most one gripper (the thesis' Fig. 6.1 generalised). Most grasps first."""
    allowed = {g.name: [h for (gg, h) in spec.allowed if gg == g.name] for g in spec.grippers}
    out: list[Assignment] = []

    def extend(i: int, taken: tuple[tuple[str, str], ...]) -> None:
        if i == len(spec.grippers):
            out.append(taken)
            return
        g = spec.grippers[i].name
        extend(i + 1, taken)
        for h in allowed[g]:
            if all(h != hh for _, hh in taken):
                extend(i + 1, taken + ((g, h),))

    extend(0, ())
    return sorted(out, key=lambda a: -len(a))


def enumerate_modes(spec: GraphSpec) -> list[Mode]:
    """Each assignment times every choice of surface for the free-flying objects it leaves resting."""
    handle_object = {h.name: h.object for h in spec.handles}
    modes = []
    for a in enumerate_assignments(spec):
        held = {handle_object[h] for _, h in a}
        resting = [o for o in spec.objects if not o.articulated and o.name not in held]
        for choice in product(*[[(o.name, s.name) for s in o.surfaces] for o in resting]):
            modes.append(Mode(a, tuple(choice)))
    return modes


def state_name(a: Assignment, rests=(), several=frozenset()) -> str:
    """`free`, `ur5.gripper grasps box.top`, and `box on drawer.inside` for objects with several surfaces."""
    parts = [f"{g} grasps {h}" for g, h in a] + [f"{o} on {s}" for o, s in rests if o in several]
    return ", ".join(parts) if parts else "free"


class GraphBuilder:
    """Builds states, edges and transitions; constraints come from one ProjectorFactory so they are shared."""

    def __init__(self, spec: GraphSpec, scene: Scene, global_constraints=()):
        self.spec = spec
        self.scene = scene
        self.factory = ProjectorFactory(scene, spec)
        self.global_constraints = tuple(global_constraints)
        self.handles: dict[str, HandleInfo] = {h.name: h for h in spec.handles}
        self.several = frozenset(o.name for o in spec.objects if len(o.surfaces) > 1)
        self.states: dict[Mode, State] = {}
        self.waypoints: list[State] = []
        self.edges: list[Edge] = []
        self.transitions: dict[str, list[tuple[list[Edge], str, str]]] = {}

    # -- states --------------------------------------------------------------------------------------------
    def held_objects(self, m: Mode) -> set[str]:
        return {self.handles[h].object for _, h in m.grasps}

    def fixed(self, m: Mode) -> tuple:
        grasps = [self.factory.grasp(g, h) for g, h in m.grasps]
        grasps += [c for g, h in m.grasps if (c := self.factory.grasp_complement(g, h)) is not None]
        rests = [self.factory.placement(o, s) for o, s in m.rests]
        return self.global_constraints + tuple(grasps + rests)

    def leaf(self, m: Mode) -> tuple:
        held = self.held_objects(m)
        comps = [self.factory.placement_complement(o, s) for o, s in m.rests]
        for o in self.spec.objects:
            if o.articulated and o.name not in held:
                comps += list(self.factory.locked_joints(o.name))
        return tuple(comps)

    def contacts(self, m: Mode) -> frozenset:
        pairs = set()
        for g, h in m.grasps:
            pairs |= self.factory.grasp_contacts(g, h)
        for o, s in m.rests:
            pairs |= self.factory.rest_contacts(o, s)
        return frozenset(pairs)

    def main_state(self, m: Mode) -> State:
        grasps = tuple(self.factory.grasp_record(g, h) for g, h in m.grasps)
        return State(
            state_name(m.grasps, m.rests, self.several),
            self.fixed(m),
            self.leaf(m),
            grasps,
            priority=len(m.grasps),
            allowed_contacts=self.contacts(m),
        )

    # -- edges ---------------------------------------------------------------------------------------------
    def path(self, m: Mode) -> tuple:
        return self.fixed(m) + self.leaf(m)

    def loop(self, m: Mode) -> None:
        s = self.states[m]
        kind = "transfer" if m.grasps else "transit"
        name = "transit" if s.name == "free" else f"{kind} | {s.name}"
        e = Edge(name, kind, s, s, self.path(m), s.grasps, s.allowed_contacts, reverse=name)
        self.edges.append(e)
        self.transitions.setdefault(s.name, []).append(([e], name, kind))

    def _after_grasp(self, m: Mode, g: str, h: str) -> Mode:
        order = [x.name for x in self.spec.grippers]
        obj = self.handles[h].object
        grasps = tuple(sorted(m.grasps + ((g, h),), key=lambda p: order.index(p[0])))
        return Mode(grasps, tuple((o, s) for o, s in m.rests if o != obj))

    def grasp_pair(self, a: Mode, g: str, h: str) -> None:
        """The grasp chain from a to a + (g, h) and the release chain back, through waypoint states."""
        b = self._after_grasp(a, g, h)
        sa, sb = self.states[a], self.states[b]
        obj = self.handles[h].object
        surface = next((s for o, s in a.rests if o == obj), None)  # None: held already, or articulated
        ca, cb, both = sa.allowed_contacts, sb.allowed_contacts, sa.allowed_contacts | sb.allowed_contacts
        pa, pb = self.path(a), self.path(b)
        # A handle with free rows (a ball turning about the approach axis): the approach already holds
        # them at the handle's pose (see ProjectorFactory.grasp_complement), as the holding state does.
        complement = self.factory.grasp_complement(g, h)
        approach = pa + (complement,) if complement is not None else pa
        pre = State(
            f"{g} pregrasps {h} | {sa.name}",
            self.fixed(a) + (self.factory.pregrasp(g, h),),
            self.leaf(a),
            sa.grasps,
            -1,
            True,
            ca,
        )
        # (target state, path constraints, allowed contacts, grasps kept, forward word, backward word)
        if surface is not None:
            inter = State(
                f"{g} grasps {h} at rest | {sa.name}",
                self.fixed(a) + (self.factory.grasp(g, h),),
                self.leaf(a),
                sa.grasps,
                -1,
                True,
                both,
            )
            lifted = State(
                f"{g} lifts {h} | {sa.name}",
                self.fixed(b) + (self.factory.preplacement(obj, surface),),
                self.leaf(b),
                sb.grasps,
                -1,
                True,
                both,
            )
            vertical = pb + (self.factory.placement_complement(obj, surface),)  # the lift keeps x, y, yaw
            steps = [
                (pre, pa, ca, sa.grasps, "", "retreat"),
                (inter, approach, both, sa.grasps, "grasp", "open"),
                (lifted, vertical, both, sb.grasps, "lift", "place"),
                (sb, pb, cb, sb.grasps, "hold", ""),
            ]
        else:
            steps = [(pre, pa, ca, sa.grasps, "", "retreat"), (sb, approach, both, sa.grasps, "grasp", "")]
        self.waypoints += [st for st, *_ in steps[:-1]]
        suffix = f" | {sa.name}" if sa.name != "free" else ""
        grasp_name, release_name = f"{g} grasps {h}{suffix}", f"{g} releases {h}{suffix}"
        fwd = [f"{grasp_name} | {w}" if w else grasp_name for *_, w, _ in steps]
        back = [f"{release_name} | {w}" if w else release_name for *_, w in steps]
        sources = [sa] + [st for st, *_ in steps[:-1]]
        forward = [
            Edge(fwd[k], "grasp", sources[k], st, p, gr, c, reverse=back[k])
            for k, (st, p, c, gr, _, _) in enumerate(steps)
        ]
        backward = [
            Edge(back[k], "release", st, sources[k], p, gr, c, reverse=fwd[k])
            for k, (st, p, c, gr, _, _) in reversed(list(enumerate(steps)))
        ]
        self.edges += forward + backward
        self.transitions.setdefault(sa.name, []).append((forward, grasp_name, "grasp"))
        self.transitions.setdefault(sb.name, []).append((backward, release_name, "release"))

    # -- the graph -----------------------------------------------------------------------------------------
    def build(self) -> ConstraintGraph:
        modes = enumerate_modes(self.spec)
        for m in modes:
            self.states[m] = self.main_state(m)
        for m in modes:
            self.loop(m)
        for m in modes:
            for g, h in self.spec.allowed:
                if all(g != gg for gg, _ in m.grasps) and all(h != hh for _, hh in m.grasps):
                    self.grasp_pair(m, g, h)
        states = tuple(self.states[m] for m in modes) + tuple(self.waypoints)
        return ConstraintGraph(states, tuple(self.edges), self.global_constraints, self._weighted())

    def _weighted(self) -> dict[str, tuple[Transition, ...]]:
        names = [name for _, name, _ in chain.from_iterable(self.transitions.values())]
        for name, w in self.spec.edge_weights.items():
            if name not in names:
                raise CompileError(f"no edge is named {name!r}", w.span, names_hint("edge", name, names))
        out = {}
        for state, ts in self.transitions.items():
            weights = [self._weight(name, kind) for _, name, kind in ts]
            total = sum(value for value, _ in weights)
            if total <= 0:  # every weight was written: point at the last statement, the one that zeroed it
                span = max(
                    (s for _, s in weights if s is not None), key=lambda s: (s.line, s.column), default=None
                )
                listed = ", ".join(f'"{name}" ({kind})' for _, name, kind in ts)
                raise CompileError(
                    f"every transition out of state {state!r} has probability 0",
                    span,
                    f"its transitions are: {listed}; give one a probability above 0",
                )
            out[state] = tuple(
                Transition(name, kind, tuple(edges), value / total)
                for (edges, name, kind), (value, _) in zip(ts, weights, strict=True)
            )
        return out

    def _weight(self, name: str, kind: str) -> tuple[float, object]:
        """A transition's probability weight and the span of the statement that set it (None: default)."""
        w = self.spec.edge_weights.get(name) or self.spec.kind_weights.get(kind)
        return (w.value, w.span) if w is not None else (1.0, None)


def build_graph(spec: GraphSpec, scene: Scene, global_constraints=()) -> ConstraintGraph:
    return GraphBuilder(spec, scene, global_constraints).build()
