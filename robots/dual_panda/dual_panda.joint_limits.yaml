# Joint limits of the dual Panda (dual_panda.urdf) in MoveIt's joint_limits.yaml format, read
# by fold-plan beside the URDF (docs/robots.md says what it does with each key).
#
# Source: MoveIt's Panda configuration, https://github.com/moveit/moveit_resources,
# commit 232a920496bdbc8c05d488ba4b6f1f13de195351, panda_moveit_config/config/joint_limits.yaml
# (licence BSD per its package.xml; the repository has no licence text file). Its values per joint, copied for both arms (panda_1_,
# panda_2_ here for its panda_), with the ROS 2 key robot_description_planning dropped:
# - velocities: 2.175 rad/s (joints 1-4) and 2.61 rad/s (5-7), the URDF's own, so
#   has_velocity_limits: false here (they would not tighten anything);
# - accelerations: 3.75, 1.875, 2.5, 3.125, 3.75, 5, 5 rad/s^2;
# - the fingers: 0.1 m/s (the URDF says 0.2), no acceleration limit (fold-plan holds the
#   fingers still);
# - jerk: the file gives 500 rad/s^3 and says what it means: "As MoveIt! does not support
#   jerk limits, the acceleration limits provided here are the highest values that
#   guarantee that no jerk limits will be violated" with Euler differentiation at 1 ms (a
#   jump from -a to a in one 1 kHz cycle). fold-plan's timing (TOPP-RA) limits
#   accelerations, not jerk, as MoveIt's does, so the jerk is left out here
#   (has_jerk_limits: false) and the accelerations carry it as MoveIt intends. Franka's
#   datasheet limits (15-20 rad/s^2, 7500-10000 rad/s^3) are four times these.
joint_limits:
  panda_1_joint1:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 3.75
    has_jerk_limits: false
  panda_1_joint2:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 1.875
    has_jerk_limits: false
  panda_1_joint3:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 2.5
    has_jerk_limits: false
  panda_1_joint4:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 3.125
    has_jerk_limits: false
  panda_1_joint5:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 3.75
    has_jerk_limits: false
  panda_1_joint6:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  panda_1_joint7:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  panda_2_joint1:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 3.75
    has_jerk_limits: false
  panda_2_joint2:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 1.875
    has_jerk_limits: false
  panda_2_joint3:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 2.5
    has_jerk_limits: false
  panda_2_joint4:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 3.125
    has_jerk_limits: false
  panda_2_joint5:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 3.75
    has_jerk_limits: false
  panda_2_joint6:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  panda_2_joint7:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  panda_1_finger_joint1:
    has_velocity_limits: true
    max_velocity: 0.1
    has_acceleration_limits: false
  panda_1_finger_joint2:
    has_velocity_limits: true
    max_velocity: 0.1
    has_acceleration_limits: false
  panda_2_finger_joint1:
    has_velocity_limits: true
    max_velocity: 0.1
    has_acceleration_limits: false
  panda_2_finger_joint2:
    has_velocity_limits: true
    max_velocity: 0.1
    has_acceleration_limits: false
