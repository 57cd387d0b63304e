"""Resolved task → constraint graph: states for grasp assignments, loops, grasp/release chains through waypoints."""

from __future__ import annotations

from itertools import chain

from leafwise.runtime.graph import ConstraintGraph, Edge, Grasp, State, Transition
from leafwise.runtime.scene import Scene

from .errors import CompileError, names_hint
from .projectors import ProjectorFactory
from .resolved import GraphSpec, HandleInfo

Assignment = tuple[tuple[str, str], ...]  # (gripper, handle) pairs in gripper order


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


def state_name(a: Assignment) -> str:
    return ", ".join(f"{g} grasps {h}" for g, h in a) if a else "free"


class GraphBuilder:
    """Builds states, edges and transitions; constraints come from one ProjectorFactory so they are shared."""

    def __init__(self, spec: GraphSpec, scene: Scene, global_constraints=()):
        self.spec = spec
        self.scene = scene
        self.factory = ProjectorFactory(scene, spec)
        self.global_constraints = tuple(global_constraints)
        self.handles: dict[str, HandleInfo] = {h.name: h for h in spec.handles}
        self.states: dict[Assignment, State] = {}
        self.waypoints: list[State] = []
        self.edges: list[Edge] = []
        self.transitions: dict[str, list[tuple[list[Edge], str, str]]] = {}

    # -- states --------------------------------------------------------------------------------------------
    def held_objects(self, a: Assignment) -> set[str]:
        return {self.handles[h].object for _, h in a}

    def fixed(self, a: Assignment) -> tuple:
        held = self.held_objects(a)
        grasps = [self.factory.grasp(g, h) for g, h in a]
        rests = [self.factory.placement(o.name) for o in self.spec.objects
                 if o.name not in held and not o.articulated]
        return self.global_constraints + tuple(grasps + rests)

    def leaf(self, a: Assignment) -> tuple:
        held = self.held_objects(a)
        comps = [c for g, h in a if (c := self.factory.grasp_complement(g, h)) is not None]
        for o in self.spec.objects:
            if o.name in held:
                continue
            comps += list(self.factory.locked_joints(o.name)) if o.articulated else [
                self.factory.placement_complement(o.name)]
        return tuple(comps)

    def contacts(self, a: Assignment) -> frozenset:
        held = self.held_objects(a)
        pairs = set()
        for g, h in a:
            pairs |= self.factory.grasp_contacts(g, h)
        for o in self.spec.objects:
            if o.name not in held and o.rests_on is not None:
                pairs |= self.factory.rest_contacts(o.name)
        return frozenset(pairs)

    def grasps(self, a: Assignment) -> tuple[Grasp, ...]:
        return tuple(self.factory.grasp_record(g, h) for g, h in a)

    def main_state(self, a: Assignment) -> State:
        return State(state_name(a), self.fixed(a), self.leaf(a), self.grasps(a), priority=len(a),
                     allowed_contacts=self.contacts(a))

    # -- edges ---------------------------------------------------------------------------------------------
    def path(self, a: Assignment) -> tuple:
        return self.fixed(a) + self.leaf(a)

    def loop(self, a: Assignment) -> None:
        s = self.states[a]
        kind = "transfer" if a else "transit"
        name = "transit" if not a else f"transfer | {s.name}"
        e = Edge(name, kind, s, s, self.path(a), s.grasps, s.allowed_contacts, reverse=name)
        self.edges.append(e)
        self.transitions.setdefault(s.name, []).append(([e], name, kind))

    def grasp_pair(self, a: Assignment, g: str, h: str) -> None:
        """The grasp chain from a to a + (g, h) and the release chain back, through waypoint states."""
        order = [x.name for x in self.spec.grippers]
        b = tuple(sorted(a + ((g, h),), key=lambda p: order.index(p[0])))
        sa, sb = self.states[a], self.states[b]
        obj = self.handles[h].object
        rests = obj not in self.held_objects(a) and any(
            o.name == obj and not o.articulated for o in self.spec.objects)
        ca, cb, both = sa.allowed_contacts, sb.allowed_contacts, sa.allowed_contacts | sb.allowed_contacts
        pa, pb = self.path(a), self.path(b)
        pre = State(f"{g} pregrasps {h} | {sa.name}", self.fixed(a) + (self.factory.pregrasp(g, h),),
                    self.leaf(a), sa.grasps, -1, True, ca)
        # (target state, path constraints, allowed contacts, grasps kept, forward word, backward word)
        if rests:
            inter = State(f"{g} grasps {h} at rest | {sa.name}", self.fixed(a) + (self.factory.grasp(g, h),),
                          self.leaf(a), sa.grasps, -1, True, both)
            lifted = State(f"{g} lifts {h} | {sa.name}", self.fixed(b) + (self.factory.preplacement(obj),),
                           self.leaf(b), sb.grasps, -1, True, both)
            vertical = pb + (self.factory.placement_complement(obj),)  # the lift keeps x, y, yaw
            steps = [(pre, pa, ca, sa.grasps, "", "retreat"), (inter, pa, both, sa.grasps, "grasp", "open"),
                     (lifted, vertical, both, sb.grasps, "lift", "place"), (sb, pb, cb, sb.grasps, "hold", "")]
        else:
            steps = [(pre, pa, ca, sa.grasps, "", "retreat"), (sb, pa, both, sa.grasps, "grasp", "")]
        self.waypoints += [st for st, *_ in steps[:-1]]
        suffix = f" | {sa.name}" if a else ""
        grasp_name, release_name = f"{g} grasps {h}{suffix}", f"{g} releases {h}{suffix}"
        fwd = [f"{grasp_name} | {w}" if w else grasp_name for *_, w, _ in steps]
        back = [f"{release_name} | {w}" if w else release_name for *_, w in steps]
        sources = [sa] + [st for st, *_ in steps[:-1]]
        forward = [Edge(fwd[k], "grasp", sources[k], st, p, gr, c, reverse=back[k])
                   for k, (st, p, c, gr, _, _) in enumerate(steps)]
        backward = [Edge(back[k], "release", st, sources[k], p, gr, c, reverse=fwd[k])
                    for k, (st, p, c, gr, _, _) in reversed(list(enumerate(steps)))]
        self.edges += forward + backward
        self.transitions.setdefault(sa.name, []).append((forward, grasp_name, "grasp"))
        self.transitions.setdefault(sb.name, []).append((backward, release_name, "release"))

    # -- the graph -----------------------------------------------------------------------------------------
    def build(self) -> ConstraintGraph:
        assignments = enumerate_assignments(self.spec)
        for a in assignments:
            self.states[a] = self.main_state(a)
        for a in assignments:
            self.loop(a)
        for a in assignments:
            for g, h in self.spec.allowed:
                if all(g != gg for gg, _ in a) and all(h != hh for _, hh in a):
                    self.grasp_pair(a, g, h)
        states = tuple(self.states[a] for a in assignments) + tuple(self.waypoints)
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
