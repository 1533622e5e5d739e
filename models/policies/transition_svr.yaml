# Transition policy (the paper's Section V): the periodic gaits from -0.4 to 0.6 m/s on
# flat ground plus the three-step transition gaits between them, from
# unperturbed and perturbed starts; the features are the reduced-order state
# at the step's start, the previous step's speed and the commanded speed.
name: transition_svr
method: svr_rbf
features: [stance_leg_angle, stance_leg_rate, previous_step_speed, commanded_speed]
training:
  libraries: [../gaits/train_periodic.jsonl, ../gaits/train_transition.jsonl]
  kinds: [periodic, transition, perturbed]
  terrain_height: 0.0
  speed_range: [-0.4, 0.6]
# C and gamma: the 3 x 3 grid C 10, 100, 1000 x gamma 0.1, 0.3, 1 chose one of
# these four for 29 of the 30 outputs; the larger training set makes each fit
# about 2.7 times as long.
svr: {c: [100, 1000], gamma: [0.1, 0.3], epsilon: [0.01], folds: 5, seed: 1}
