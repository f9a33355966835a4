# Kinect v1 model in front of the shelf (docs/design.md section 3).
# Pose in the shelf frame; yaw 180 looks along -x, pitch tilts it down.
camera:
  width_px: 640
  height_px: 480
  fx: 525
  fy: 525
  cx: 319.5
  cy: 239.5
  position_cm: [84, 17, 12]
  yaw_deg: 180
  pitch_deg: 0
  min_depth_m: 0.4
  max_depth_m: 4.0
