# Joint limits of the CloPeMa testbed in MoveIt's joint_limits.yaml format (read by
# fold-plan beside robots/clopema.urdf; docs/robots.md says what it does with each key).
#
# Velocities: the URDF's (arm axes S 220, L 200, U 220, R 410, B 410, T 610 deg/s; torso
# 163 deg/s); this file does not change them (has_velocity_limits: false).
#
# Accelerations: Yaskawa publishes none for the MA1400 or the R750 torso, and MoveIt's setup
# assistant writes none. 5 rad/s^2 for every joint is a chosen value, not a measured one:
# the "plausible" limit of fold-plan's issue 13, which takes the slowest arm axis (L,
# 3.49 rad/s) to full speed in 0.7 s. Replace it with your controller's values before
# relying on the timing.
#
# Jerk: none given (has_jerk_limits: false).
joint_limits:
  ext_axis:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r1_joint_s:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r1_joint_l:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r1_joint_u:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r1_joint_r:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r1_joint_b:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r1_joint_t:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r2_joint_s:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r2_joint_l:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r2_joint_u:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r2_joint_r:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r2_joint_b:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
  r2_joint_t:
    has_velocity_limits: false
    has_acceleration_limits: true
    max_acceleration: 5.0
    has_jerk_limits: false
