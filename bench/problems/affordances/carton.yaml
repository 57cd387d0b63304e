# The shelf family's object (models/carton.urdf, bench/families.py ur5_shelf): a carton 4 x 4 cm and 14 cm
# tall, taken from the side only; origin at its centre. Imported once per instance
# (`import "affordances/carton.yaml" as carton1`).
kind: object
name: carton
urdf: ../models/carton.urdf
root_joint: freeflyer
handles:
  # Handle frame at the carton's centre, the carton's own axes: its x (the approach axis) is the carton's
  # +x, so the gripper comes in horizontally, from the carton's -x face; its y (the fingers' closing
  # direction) is the carton's y; its z is up. The UR5's wrist then sits on the approach line behind the
  # gripper (from 4.5 to 19 cm behind the handle, within 4-6 cm of the line): whatever stands there blocks
  # the grasp.
  - name: side
    frame: carton
    pose: [0, 0, 0, 0, 0, 0, 1]
    approach: [1, 0, 0]
    clearance: 0.05  # [m]
    mask: [true, true, true, true, true, true]
contacts:
  # the bottom face; counter-clockwise seen from below: outward normal -z
  - name: bottom
    link: carton
    polygon:
      - [-0.02, -0.02, -0.07]
      - [-0.02, 0.02, -0.07]
      - [0.02, 0.02, -0.07]
      - [0.02, -0.02, -0.07]
