# UR3 arm with the two-finger gripper of example-robot-data (the robot of HPP's ur3-spheres benchmark),
# bolted to the world (place its base in the task).
#
# Its gripper is the UR5's (measured with pinocchio on ur3_gripper.urdf's collision model, in tool0): two
# 5 x 20 x 50 mm finger boxes centred at x = ±0.03, z = 0.035 (inner faces 5.5 cm apart, from z = 0.01 to
# the tips at z = 0.06) and a 65 x 20 x 5 mm palm plate at z = 0.01; tool0 is 8.23 cm past wrist_3_link.
#
# Gripper frame (the SRDF's, repeated here to add contact_links): origin on tool0's z axis at z = 0.055,
# midway between the fingers and 5 mm inside their tips; axes, in tool0:
#   x = tool0 +z   the approach direction: out of the palm, between the fingers;
#   y = tool0 +x   the closing direction: from one finger to the other;
#   z = tool0 +y   along the fingers' 2 cm width.
# A 4 cm ball held with its centre at the gripper origin clears each finger by 7.5 mm and the palm by
# 2.25 cm. Clearance 3 cm, the SRDF's (HPP's): with the ball's 2.5 cm, the pregrasp holds the gripper
# origin 5.5 cm before the handle, the fingertips 3 cm above the ball's top.
kind: robot
name: ur3
urdf: package://example-robot-data/robots/ur_description/urdf/ur3_gripper.urdf
srdf: package://example-robot-data/robots/ur_description/srdf/ur3_gripper.srdf
root_joint: fixed
grippers:
  - name: gripper
    frame: tool0
    # [x, y, z, qx, qy, qz, qw]: the SRDF's "0 0 0.055 0.5 -0.5 -0.5 -0.5" (w first) in XYZQUAT
    pose: [0, 0, 0.055, -0.5, -0.5, -0.5, 0.5]
    clearance: 0.03  # [m]
    contact_links: [tool0]  # the fingers and palm are collision boxes of tool0
