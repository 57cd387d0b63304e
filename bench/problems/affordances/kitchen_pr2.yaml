# The PR2 of specs/affordances/pr2.yaml (example-robot-data, planar base, the grippers of
# pr2_manipulation.srdf with their contact links) for the kitchen problem, plus what HPP's
# pr2-manipulation-kitchen problem adds: its left gripper's two finger joints are locked open (HPP:
# LockedJoint l_gripper_l_finger_joint = l_gripper_r_finger_joint = 0.5 on the whole graph). The task
# language sets joint values but locks none, so the lock is written as two robot constraints, held in every
# state with the value of the start configuration (the task gives 0.5): each finger's orientation relative
# to the palm about the finger joint's axis (z of the finger link; the joint's origin has no rotation),
# which leaves exactly the joint's one coordinate constrained.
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
constraints:
  - name: l_gripper_l_finger_locked
    type: pose
    frame: l_gripper_l_finger_link
    relative_to: l_gripper_palm_link
    rows: [rz]
  - name: l_gripper_r_finger_locked
    type: pose
    frame: l_gripper_r_finger_link
    relative_to: l_gripper_palm_link
    rows: [rz]
