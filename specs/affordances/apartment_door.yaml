# The apartment's door: a 0.89 x 2.03 m leaf on the revolute joint `hinge` (0 closed .. 1.7 rad open towards
# its +y, the handle's side) in a frame bolted to the world; a vertical bar handle 1.0 m above the floor,
# 0.82 m from the hinge. Origin on the floor at the hinge side of the doorway (see models/apartment_door.urdf);
# in the apartment it stands at (0.95, 2.05, 0) rpy (0, 0, 180 deg) and opens into the room.
kind: object
name: apartment_door
urdf: ../models/apartment_door.urdf
root_joint: fixed
handles:
  # Handle frame on the bar's axis at its middle, rotated -90 deg about z: its x (the approach axis) points
  # from the room into the leaf, its y (the fingers' closing direction) runs along the leaf's width, its z
  # up the bar. A gripper whose frame has x out of the palm and y from one finger to the other (ur5.yaml's
  # convention; pr2.yaml, talos.yaml) closes around the bar with its fingers horizontal.
  - name: handle
    frame: bar
    pose: [0, 0, 0, 0, 0, -0.70710678, 0.70710678]
    approach: [1, 0, 0]
    clearance: 0.05  # [m] the pregrasp stands 5 cm out of the bar, 11 cm from the leaf
    mask: [true, true, true, true, true, true]
    offset: 0.0
  # The same frame with the hand held 5 cm before the bar (thesis §7.1: HRP-2's hand stays 5 cm before the
  # handle, at a fixed position with respect to the door): humanoid specs allow only this one.
  - name: handle_far
    frame: bar
    pose: [0, 0, 0, 0, 0, -0.70710678, 0.70710678]
    approach: [1, 0, 0]
    clearance: 0.05  # [m]
    mask: [true, true, true, true, true, true]
    offset: 0.05  # [m]
