"""The check stage: what can be said of a compiled task before any search, each a located CompileError at the
statement that causes it: collisions at the start and the goal (collisions.py), objects that must move but
that no gripper may grasp, a goal the start already meets, a robot with every joint locked (moves.py),
handles and goal spots beyond an arm's reach (reach.py), a goal state no sequence of transitions reaches
(reachability.py), a contact polygon whose normal points into its link's geometry (contacts.py); and the
warnings, what compiles but is likely a mistake: a handle's approach pointing away from its object
(approach.py)."""

from .approach import approach_warnings
from .collisions import check_free
from .contacts import check_contact_sides
from .facts import Facts
from .moves import check_moves
from .reach import check_reach
from .reachability import check_held_on_the_way, check_reachable

__all__ = [
    "Facts",
    "approach_warnings",
    "check_contact_sides",
    "check_free",
    "check_moves",
    "check_reach",
    "check_held_on_the_way",
    "check_reachable",
]
