# Transition policy (the paper's Section V): the periodic gaits from -0.4 to 0.6 m/s on
# flat ground plus the three-step transition gaits between them, from
# unperturbed and perturbed starts; the features are the reduced-order state
# at the step's start, the previous step's speed and the commanded speed.
name: transition_nn
method: mlp_tanh
features: [stance_leg_angle, stance_leg_rate, previous_step_speed, commanded_speed]
training:
  libraries: [../gaits/train_periodic.jsonl, ../gaits/train_transition.jsonl]
  kinds: [periodic, transition, perturbed]
  terrain_height: 0.0
  speed_range: [-0.4, 0.6]
mlp: {hidden: [12], max_iterations: 500, validation_fraction: 0.15, max_validation_failures: 6,
      restarts: 8, seed: 1}
