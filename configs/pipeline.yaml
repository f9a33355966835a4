# Scale presets of `actsee pipeline` (docs/pipeline.md). The three datasets
# are made with different seeds, so training, calibration and test never
# share a scene. Changing a value here makes the stages that use it stale.
# target_prior: the benchmark stages' belief prior P(target type), a number
# strictly between 0 and 1; null (or no key): uniform over each shape class.
seeds:
  train: 1101
  calibration: 2202
  test: 3303
  benchmark: 4404
scales:
  smoke:
    train_scenes: 40
    calibration_scenes: 40
    test_scenes: 20
    svm_search_samples: 400
    svm_fine_grid: false
    table_cross_validation: false
    look_pair_scenes: 40
    runs: 5
    perception_runs: 2
    despot_trials: 50
    despot_scenarios: 100
    target_prior: null
  default:
    train_scenes: 300
    calibration_scenes: 30000
    test_scenes: 150
    svm_search_samples: 2000
    svm_fine_grid: false
    table_cross_validation: true
    look_pair_scenes: 30000
    runs: 30
    perception_runs: 30
    despot_trials: 1000
    despot_scenarios: 200
    target_prior: null
  paper:
    train_scenes: 2000
    calibration_scenes: 40000
    test_scenes: 1000
    svm_search_samples: 4000
    svm_fine_grid: true
    table_cross_validation: true
    look_pair_scenes: 40000
    runs: 100
    perception_runs: 100
    despot_trials: 1000
    despot_scenarios: 500
    target_prior: null
