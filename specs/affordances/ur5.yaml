# UR5 arm with the two-finger gripper of example-robot-data, bolted to the world (place its base in the task).
#
# The gripper is modelled on `tool0`, whose URDF carries two 5 x 20 x 50 mm finger boxes centred at
# x = ±0.03, z = 0.035 (inner faces 5.5 cm apart, from z = 0.01 to the tips at z = 0.06) and a palm
# plate at z = 0.01.
#
# Gripper frame (the SRDF's, repeated here to add contact_links): origin on tool0's z axis at z = 0.055,
# midway between the fingers and 5 mm inside their tips; axes, in tool0:
#   x = tool0 +z   the approach direction: out of the palm, between the fingers;
#   y = tool0 +x   the closing direction: from one finger to the other;
#   z = tool0 +y   along the fingers' 2 cm width.
# Convention: when grasped, the gripper frame coincides with the handle frame, and the gripper moves
# along the handle's `approach` axis to grasp. With this gripper, handles therefore use approach [1, 0, 0]
# and orient their x axis the way the gripper should come in (HPP's convention, so SRDF handles fit).
kind: robot
name: ur5
urdf: package://example-robot-data/robots/ur_description/urdf/ur5_gripper.urdf
srdf: package://example-robot-data/robots/ur_description/srdf/ur5_gripper.srdf
root_joint: fixed
grippers:
  - name: gripper
    frame: tool0
    # [x, y, z, qx, qy, qz, qw]: the SRDF's "0 0 0.055 0.5 -0.5 -0.5 -0.5" (w first) in XYZQUAT
    pose: [0, 0, 0.055, -0.5, -0.5, -0.5, 0.5]
    clearance: 0.03  # [m]
    contact_links: [tool0]  # the fingers and palm are collision boxes of tool0
