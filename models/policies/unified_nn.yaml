# The unified policy (the paper's Section VIII-D): one network over all five
# features, trained on the periodic gaits from -0.4 to 0.6 m/s over the speed x terrain-
# height grid and the transition gaits.
name: unified_nn
method: mlp_tanh
features: [stance_leg_angle, stance_leg_rate, previous_step_speed, commanded_speed, terrain_height]
training:
  libraries: [../gaits/train_periodic.jsonl, ../gaits/train_transition.jsonl]
  kinds: [periodic, transition, perturbed]
  speed_range: [-0.4, 0.6]
mlp: {hidden: [14], max_iterations: 500, validation_fraction: 0.15, max_validation_failures: 6,
      restarts: 8, seed: 1}
