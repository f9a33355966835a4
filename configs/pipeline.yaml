# Scale presets of `actsee pipeline` (docs/pipeline.md). The three datasets
# are made with different seeds, so training, calibration and test never
# share a scene. Changing a value here makes the stages that use it stale.
# target_prior: the benchmark stages' belief prior P(target type), a number
# strictly between 0 and 1; null (or no key): uniform over each shape class.
# discount (optional): the benchmark stages' gamma in (0, 1); no key: 0.95.
# The tables fit's confusable-pose weights (tables fit --confusable*,
# docs/tables.md "Confusable poses"), each optional, here with its default:
#   confusable: fit            # or off: the groups with every eps 0
#   confusable_tau: 0.3        # a view is far above this mass, in (0, 1)
#   confusable_clear_max: 0.15 # a cell is clear below this mass, in (0, 1]
#   confusable_prior: 20       # m0, the shrinkage toward the pooled eps, >= 0
#   confusable_alpha: 0.05     # eps only where the far views are significant, in (0, 1]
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
