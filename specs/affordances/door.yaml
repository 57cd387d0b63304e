# A 0.5 x 0.7 m door on the revolute joint `hinge` (0 closed .. 1.7 rad open towards +y) in a frame
# bolted to the world; origin on the floor at the hinge side of the doorway (see models/door.urdf).
kind: object
name: door
urdf: ../models/door.urdf
root_joint: fixed
handles:
  # Handle frame on the vertical bar's axis, rotated -90 deg about z: its x (the approach axis) points
  # from the robot's side (+y) into the leaf, its y (the closing direction) runs along the leaf's width,
  # its z along the bar.
  - name: handle
    frame: bar
    pose: [0, 0, 0, 0, 0, -0.70710678, 0.70710678]
    approach: [1, 0, 0]
    clearance: 0.05  # [m]
    mask: [true, true, true, true, true, true]
