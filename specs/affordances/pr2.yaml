# PR2 (example-robot-data) on its mobile base: a planar root joint (x, y, yaw on the floor; place it with
# `pr2 at (x, y, 0) rpy (0, 0, yaw)`), the torso lift and two 7-dof arms with parallel grippers.
#
# The SRDF (pr2_manipulation.srdf) declares HPP grippers l_gripper and r_gripper (clearance 0.03) at the
# identity of l_/r_gripper_tool_frame; they are repeated here only to add their contact_links. Measured with
# pinocchio forward kinematics (collision hulls expressed in the tool frame, fingers at joint value 0, i.e.
# closed): the tool frame sits between the finger tips, the tips' pads span x in [-0.038, 0.019] and
# |y| <= 0.044, the palm x in [-0.151, -0.055]. So, in ur5.yaml's convention:
#   x = tool frame +x   the approach direction: out of the palm, between the fingers;
#   y = tool frame +y   the closing direction: from one finger to the other;
#   z = tool frame +z   across the fingers (their pads are 2.2 cm wide).
# Handles written for that convention (approach [1, 0, 0]) fit the PR2 as they are.
# The finger joints (l_gripper_l_finger_joint, ..._tip_joint, ...) are independent joints of the model (the
# URDF's <mimic> tags are not applied): give them values in the scene to open the grippers.
kind: robot
name: pr2
urdf: package://example-robot-data/robots/pr2_description/urdf/pr2.urdf
srdf: package://example-robot-data/robots/pr2_description/srdf/pr2_manipulation.srdf
root_joint: planar
grippers:
  - name: l_gripper
    frame: l_gripper_tool_frame
    pose: [0, 0, 0, 0, 0, 0, 1]
    clearance: 0.03  # [m] as in the SRDF
    contact_links: [l_gripper_palm_link, l_gripper_l_finger_link, l_gripper_r_finger_link,
                    l_gripper_l_finger_tip_link, l_gripper_r_finger_tip_link]
  - name: r_gripper
    frame: r_gripper_tool_frame
    pose: [0, 0, 0, 0, 0, 0, 1]
    clearance: 0.03  # [m]
    contact_links: [r_gripper_palm_link, r_gripper_l_finger_link, r_gripper_r_finger_link,
                    r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link]
