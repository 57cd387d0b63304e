# Talos (example-robot-data, talos_reduced.urdf: legs, torso, 7-dof arms, one joint per gripper, head) as the
# thesis' sliding humanoid (§3.2): a free-flyer root whose feet slide on the floor while the robot stays
# statically balanced. Start it with `talos config half_sitting` (the SRDF's group_state: base_link at
# z = 1.01927, soles at z = 0) and place its root with `talos at (x, y, 1.025) rpy (0, 0, yaw)` (5 mm higher:
# the foot hulls reach 0.5 mm under the soles).
#
# Grippers: the SRDF declares HPP grippers left_gripper and right_gripper (clearance 0.03) on
# gripper_{left,right}_base_link (the hand's base, under the wrist's force sensor); they are repeated here
# only to add their contact_links. Checked with pinocchio forward kinematics at half_sitting (the collision
# hulls expressed in the base link; gripper joint 0 = open): the fingers hang along the base link's -z; two
# finger tips at y in [0.046, 0.071] and one at y in [-0.071, -0.046] (9.2 cm apart), from z = -0.091 to the
# tips at z = -0.152; the palm (motor links) ends at z = -0.101. The SRDF's gripper frame: origin on the base
# link's z axis at z = -0.13, between the finger tips (a bar of radius 0.012 there clears every hand link by
# 3.1 cm, coal distances), and, in the base link:
#   left:  x = -z (out of the palm, along the fingers), y = +y (closing), z = +x   (+90 deg about y)
#   right: x = -z, y = -y, z = -x   (the left one turned 180 deg about its x: the hands are mirrored)
# That is ur5.yaml's convention (x = approach, y = closing): handles with approach [1, 0, 0] fit.
#
# Handles for the humanoid: the thesis keeps HRP-2's hand 5 cm before the door handle (§7.1). `offset` is a
# handle parameter, so the door and the cabinet offer a second handle `handle_far` (offset 0.05) next to
# `handle` (offset 0); humanoid specs allow only it: `allow talos.* grasps apartment_door.handle_far`.
kind: robot
name: talos
urdf: package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf
srdf: package://example-robot-data/robots/talos_data/srdf/talos.srdf
root_joint: freeflyer
grippers:
  - name: left_gripper
    frame: gripper_left_base_link
    # [x, y, z, qx, qy, qz, qw]: the SRDF's "0 0 -0.13 0.707106 0 0.707106 0" (w first)
    pose: [0, 0, -0.13, 0, 0.70710678, 0, 0.70710678]
    clearance: 0.03  # [m] as in the SRDF
    contact_links: [gripper_left_base_link, gripper_left_motor_double_link, gripper_left_motor_single_link,
                    gripper_left_inner_double_link, gripper_left_inner_single_link,
                    gripper_left_fingertip_1_link, gripper_left_fingertip_2_link, gripper_left_fingertip_3_link]
  - name: right_gripper
    frame: gripper_right_base_link
    # the SRDF's "0 0 -0.13 0 -0.707106 0 0.707106" (w first)
    pose: [0, 0, -0.13, -0.70710678, 0, 0.70710678, 0]
    clearance: 0.03  # [m]
    contact_links: [gripper_right_base_link, gripper_right_motor_double_link, gripper_right_motor_single_link,
                    gripper_right_inner_double_link, gripper_right_inner_single_link,
                    gripper_right_fingertip_1_link, gripper_right_fingertip_2_link, gripper_right_fingertip_3_link]
# The sliding robot's quasi-static balance (thesis §3.2), kept at its start values in every state.
constraints:
  # the right foot parallel to the floor and at a constant height (it slides: x, y, yaw stay free)
  - name: right_foot_on_floor
    type: pose
    frame: right_sole_link
    relative_to: world
    rows: [z, rx, ry]
  # the left foot fixed relative to the right foot
  - name: left_foot_fixed
    type: pose
    frame: left_sole_link
    relative_to: right_sole_link
    rows: [x, y, z, rx, ry, rz]
  # the centre of mass projected at a fixed point of the support (its start point, between the feet)
  - name: com_over_feet
    type: com
    relative_to: right_sole_link
    rows: [x, y]
  # the centre of mass at a constant height (cart-table model)
  - name: com_height
    type: com
    relative_to: world
    rows: [z]
  # the waist vertical (cart-table model)
  - name: waist_vertical
    type: pose
    frame: base_link
    relative_to: world
    rows: [rx, ry]
