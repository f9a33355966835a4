# Datagen defaults (docs/design.md section 4, docs/datagen.md): how scenes are
# sampled, lit, sensed by the Kinect model, segmented and described.
# The world itself (catalog, shelf, camera) lives in its own files.
datagen:
  sampler:
    min_objects: 1
    max_objects: 8
    margin_cm: 3               # the paper's initial-scene separation
    stratified_fraction: 0.85  # share of places that start an aimed placement (focus + occluders)
    occluder_attempts: 600     # options (occluders and a focus place) tried per aimed placement
    placement_attempts: 200
  lighting:                    # [lo, hi] ranges, drawn uniformly per scene
    azimuth_deg: [140, 220]    # where the light comes from, about z; 180 = camera side
    elevation_deg: [25, 70]
    intensity: [0.55, 0.85]
    ambient: [0.25, 0.4]
    temperature_k: [4500, 7000]   # residual cast after the camera's auto white balance
  sensor:
    enabled: true
    depth_sigma_mm: 1.2        # Kinect v1 axial sigma: 1.2 mm + 1.9 mm (z - 0.4 m)^2
    depth_sigma_quadratic_mm: 1.9
    baseline_cm: 7.5
    disparity_subpixel: 8
    edge_threshold_cm: 1.5
    edge_dropout: 0.6
    colour_sigma: 3
    white_balance_sigma: 0.03
    exposure: [0.85, 1.15]
  segmentation:
    wall_margin_cm: 0.6
    floor_ransac_threshold_cm: 0.6
    floor_removal_cm: 0.8
    ransac_iterations: 60
    ransac_stride: 4
    cluster_tolerance_cm: 1.0
    min_cluster_points: 100
    merge_fraction: 0.2
  features:
    hue_bins: 16
    saturation_bins: 4
    value_bins: 1             # H-S histogram: value follows the light, not the object
    occupancy: [8, 8, 8]
    occupancy_voxel_cm: 1.5
