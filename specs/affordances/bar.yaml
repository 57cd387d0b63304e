# A 30 cm bar with a handle at each end, picked from above (a gripper on each end hands it over);
# origin at its centre, its long axis x.
kind: object
name: bar
urdf: ../models/bar.urdf
root_joint: freeflyer
handles:
  # Handle frames 11 cm from the centre, rotated +90 deg about the bar's y: their x (the approach axis) is
  # the bar's -z, so a gripper comes down from above; their y (the fingers' closing direction) is the bar's
  # y, across the bar.
  - name: left_end
    frame: bar
    pose: [0.11, 0, 0, 0, 0.70710678, 0, 0.70710678]
    approach: [1, 0, 0]
    clearance: 0.05  # [m]
    mask: [true, true, true, true, true, true]
  - name: right_end
    frame: bar
    pose: [-0.11, 0, 0, 0, 0.70710678, 0, 0.70710678]
    approach: [1, 0, 0]
    clearance: 0.05  # [m]
    mask: [true, true, true, true, true, true]
contacts:
  # the bottom face; counter-clockwise seen from below: outward normal -z
  - name: bottom
    link: bar
    polygon:
      - [-0.15, -0.02, -0.02]
      - [-0.15, 0.02, -0.02]
      - [0.15, 0.02, -0.02]
      - [0.15, -0.02, -0.02]
