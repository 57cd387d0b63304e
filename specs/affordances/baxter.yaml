# Baxter (example-robot-data) with its two electric parallel grippers, bolted to the world: place its torso
# in the task (HPP's benchmark puts it at z = 0.926, the pedestal's foot on the floor).
#
# The SRDF (baxter_manipulation.srdf) declares HPP grippers l_gripper and r_gripper (clearance 0.025) on the
# links left_gripper / right_gripper (the "endpoint" frames, 13.27 cm out of the gripper base along its z),
# at "0 0 -0.005 -0.7071 0 0.7071 0" (w first), i.e. 5 mm back along the link's z and rotated -90 deg about
# its y. They are repeated here only to add contact_links.
#
# Measured with pinocchio forward kinematics (collision boxes expressed in the gripper frame, finger joints
# at +/-0.02 m, i.e. open as HPP locks them): the fingers lie along the gripper x from x = -0.103 to the tips
# at x = +0.010, their inner faces at y = +/-(0.008 + finger joint), so +/-0.028 when open (5.6 cm apart,
# room for a 4 cm cube) and +/-0.008 when closed; they are 4.2 cm wide (the paddle tips) along z; the
# gripper base (a cylinder of radius 2.9 cm) sits at x = -0.128. So, in ur5.yaml's convention:
#   x = link +z   the approach direction: out of the palm, between the fingers;
#   y = link +y   the closing direction: the axis of both prismatic finger joints;
#   z = link -x   across the fingers.
# Handles written for that convention (approach [1, 0, 0]) fit Baxter as they are.
# The finger joints (l_gripper_l_finger_joint in [0, 0.0208], l_gripper_r_finger_joint in [-0.0208, 0], and
# r_gripper_*) are independent joints of the model (the URDF's <mimic> is not applied): give them values in
# the scene to open the grippers.
kind: robot
name: baxter
urdf: package://example-robot-data/robots/baxter_description/urdf/baxter.urdf
srdf: package://example-robot-data/robots/baxter_description/srdf/baxter_manipulation.srdf
root_joint: fixed
grippers:
  - name: l_gripper
    frame: left_gripper
    # [x, y, z, qx, qy, qz, qw]: the SRDF's position in XYZQUAT (same rotation, the quaternion's sign flipped)
    pose: [0, 0, -0.005, 0, -0.70710678, 0, 0.70710678]
    clearance: 0.025  # [m] as in the SRDF
    contact_links: [l_gripper_l_finger, l_gripper_r_finger, l_gripper_l_finger_tip, l_gripper_r_finger_tip]
  - name: r_gripper
    frame: right_gripper
    pose: [0, 0, -0.005, 0, -0.70710678, 0, 0.70710678]
    clearance: 0.025  # [m]
    contact_links: [r_gripper_l_finger, r_gripper_r_finger, r_gripper_r_finger_tip, r_gripper_l_finger_tip]
