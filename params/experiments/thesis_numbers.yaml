# The thesis's result tables as data, for `exo-gait report --matrix` (exo_gait.experiments.matrix_tables):
# Zhang, "Active Assistance for Pathological Gait using Inverse Reinforcement Learning" (TUM, 2025),
# text in ../shared/reference/000_29ee481f9e5d6615.txt (line numbers below are of that file).
# Each value is the thesis's "mean ± std" over 10 rollouts as printed: losses of the gait against the
# healthy one, summed over the joint-position features (rad) and averaged over the timesteps; MSE and
# DTW in rad², MAE in rad. Row labels in the text are OCR-damaged ("Valillia", "Transtring weakness",
# "mopsoas weakness"); the rows are read in their table order (Pathological, then Corrected).
# A value the text does not hold is written null (shown as "—", listed as missing): none is, today.
# Algorithm and condition names are those of params/experiments/thesis.yaml and exo_gait.conditions.
tables:
  # Chapter 5, §5.2.1 "Single environment", Table 5.2 (text lines 892-902)
  - id: "5.2"
    caption: Quantified comparisons of different training techniques on the corrected gait at training
      step 1.8e7. The gait has the impairment with shortened hamstring.
    experiment: single
    steps: 18000000
    rows:
      - algorithm: gail
        condition: short_hamstring
        pathological: {mse: {mean: 0.967, std: 0.301}, mae: {mean: 1.975, std: 0.339}, dtw: {mean: 0.530, std: 0.015}}
        corrected: {mse: {mean: 0.902, std: 0.171}, mae: {mean: 1.708, std: 0.233}, dtw: {mean: 0.190, std: 0.037}}
      - algorithm: gail_sn
        condition: short_hamstring
        pathological: {mse: {mean: 0.950, std: 0.287}, mae: {mean: 1.953, std: 0.328}, dtw: {mean: 0.529, std: 0.019}}
        corrected: {mse: {mean: 1.105, std: 0.048}, mae: {mean: 1.961, std: 0.049}, dtw: {mean: 0.413, std: 0.054}}
      - algorithm: gail_gp
        condition: short_hamstring
        pathological: {mse: {mean: 0.909, std: 0.300}, mae: {mean: 1.904, std: 0.344}, dtw: {mean: 0.530, std: 0.015}}
        corrected: {mse: {mean: 0.995, std: 0.137}, mae: {mean: 1.890, std: 0.163}, dtw: {mean: 0.173, std: 0.130}}
      - algorithm: gail_sn_gp
        condition: short_hamstring
        pathological: {mse: {mean: 0.912, std: 0.291}, mae: {mean: 1.907, std: 0.335}, dtw: {mean: 0.529, std: 0.019}}
        corrected: {mse: {mean: 0.941, std: 0.040}, mae: {mean: 1.793, std: 0.050}, dtw: {mean: 0.139, std: 0.014}}
  # Appendix A.1 "Single environment: Weaker hamstring", Table A.1 (text lines 1039-1049, page 49)
  - id: "A.1"
    caption: Quantified comparisons of different training techniques on the corrected gait at training
      step 1.8e7. The gait has the impairment with weakened hamstring.
    experiment: single
    steps: 18000000
    rows:
      - algorithm: gail
        condition: weak_hamstring
        pathological: {mse: {mean: 0.861, std: 0.301}, mae: {mean: 1.669, std: 0.348}, dtw: {mean: 0.362, std: 0.082}}
        corrected: {mse: {mean: 0.885, std: 0.049}, mae: {mean: 1.763, std: 0.042}, dtw: {mean: 0.288, std: 0.051}}
      - algorithm: gail_sn
        condition: weak_hamstring
        pathological: {mse: {mean: 0.898, std: 0.271}, mae: {mean: 1.707, std: 0.320}, dtw: {mean: 0.360, std: 0.087}}
        corrected: {mse: {mean: 0.857, std: 0.189}, mae: {mean: 1.704, std: 0.205}, dtw: {mean: 0.300, std: 0.096}}
      - algorithm: gail_gp
        condition: weak_hamstring
        pathological: {mse: {mean: 0.874, std: 0.294}, mae: {mean: 1.685, std: 0.345}, dtw: {mean: 0.348, std: 0.072}}
        corrected: {mse: {mean: 0.862, std: 0.052}, mae: {mean: 1.714, std: 0.049}, dtw: {mean: 0.213, std: 0.092}}
      - algorithm: gail_sn_gp
        condition: weak_hamstring
        pathological: {mse: {mean: 0.853, std: 0.300}, mae: {mean: 1.660, std: 0.349}, dtw: {mean: 0.357, std: 0.079}}
        corrected: {mse: {mean: 0.851, std: 0.055}, mae: {mean: 1.702, std: 0.065}, dtw: {mean: 0.215, std: 0.083}}
  # Appendix A.2 "Single environment: Weaker iliopsoas", Table A.2 (text lines 1075-1086)
  - id: "A.2"
    caption: Quantified comparisons of different training techniques on the corrected gait at training
      step 1.8e7. The gait has the impairment with weakened iliopsoas.
    experiment: single
    steps: 18000000
    rows:
      - algorithm: gail
        condition: weak_iliopsoas
        pathological: {mse: {mean: 0.897, std: 0.203}, mae: {mean: 1.718, std: 0.224}, dtw: {mean: 0.352, std: 0.021}}
        corrected: {mse: {mean: 1.019, std: 0.116}, mae: {mean: 1.915, std: 0.154}, dtw: {mean: 0.248, std: 0.126}}
      - algorithm: gail_sn
        condition: weak_iliopsoas
        pathological: {mse: {mean: 0.897, std: 0.203}, mae: {mean: 1.718, std: 0.224}, dtw: {mean: 0.352, std: 0.021}}
        corrected: {mse: {mean: 0.891, std: 0.047}, mae: {mean: 1.776, std: 0.057}, dtw: {mean: 0.297, std: 0.062}}
      - algorithm: gail_gp
        condition: weak_iliopsoas
        pathological: {mse: {mean: 0.897, std: 0.203}, mae: {mean: 1.718, std: 0.224}, dtw: {mean: 0.352, std: 0.021}}
        corrected: {mse: {mean: 0.840, std: 0.348}, mae: {mean: 1.661, std: 0.316}, dtw: {mean: 0.356, std: 0.253}}
      - algorithm: gail_sn_gp
        condition: weak_iliopsoas
        pathological: {mse: {mean: 0.897, std: 0.203}, mae: {mean: 1.718, std: 0.224}, dtw: {mean: 0.352, std: 0.021}}
        corrected: {mse: {mean: 0.844, std: 0.146}, mae: {mean: 1.710, std: 0.142}, dtw: {mean: 0.434, std: 0.246}}
  # Chapter 5, §5.2.2 "Multiple environments", VDB, Table 5.3 (text lines 914-924)
  - id: "5.3"
    caption: Comparisons of losses across different environments for the agent trained by VAIL. The results
      are collected after 2.0e7 training steps. The VAIL framework includes a gradient penalty.
    experiment: unified
    steps: 20000000
    rows:
      - algorithm: vail_gp
        condition: short_hamstring
        pathological: {mse: {mean: 0.935, std: 0.295}, mae: {mean: 1.934, std: 0.338}, dtw: {mean: 0.530, std: 0.015}}
        corrected: {mse: {mean: 0.983, std: 0.031}, mae: {mean: 2.046, std: 0.032}, dtw: {mean: 0.503, std: 0.016}}
      - algorithm: vail_gp
        condition: weak_hamstring
        pathological: {mse: {mean: 0.889, std: 0.281}, mae: {mean: 1.706, std: 0.321}, dtw: {mean: 0.358, std: 0.075}}
        corrected: {mse: {mean: 1.014, std: 0.063}, mae: {mean: 1.856, std: 0.063}, dtw: {mean: 0.267, std: 0.025}}
      - algorithm: vail_gp
        condition: weak_iliopsoas
        pathological: {mse: {mean: 0.897, std: 0.203}, mae: {mean: 1.718, std: 0.224}, dtw: {mean: 0.352, std: 0.021}}
        corrected: {mse: {mean: 0.997, std: 0.053}, mae: {mean: 1.840, std: 0.061}, dtw: {mean: 0.171, std: 0.048}}
  # Chapter 5, §5.2.2 "Multiple environments", LSTM, Table 5.4 (text lines 928-936)
  - id: "5.4"
    caption: Comparisons of losses across different environments for the agent trained by GAIL combined with
      LSTM. The results are collected after 2.0e7 training steps. The framework includes a gradient penalty.
    experiment: unified
    steps: 20000000
    rows:
      - algorithm: gail_lstm_gp
        condition: short_hamstring
        pathological: {mse: {mean: 0.957, std: 0.284}, mae: {mean: 1.958, std: 0.327}, dtw: {mean: 0.530, std: 0.016}}
        corrected: {mse: {mean: 0.580, std: 0.284}, mae: {mean: 1.485, std: 0.297}, dtw: {mean: 0.533, std: 0.057}}
      - algorithm: gail_lstm_gp
        condition: weak_hamstring
        pathological: {mse: {mean: 0.867, std: 0.290}, mae: {mean: 1.674, std: 0.339}, dtw: {mean: 0.359, std: 0.082}}
        corrected: {mse: {mean: 0.925, std: 0.436}, mae: {mean: 1.776, std: 0.403}, dtw: {mean: 0.516, std: 0.060}}
      - algorithm: gail_lstm_gp
        condition: weak_iliopsoas
        pathological: {mse: {mean: 0.897, std: 0.203}, mae: {mean: 1.718, std: 0.224}, dtw: {mean: 0.352, std: 0.021}}
        corrected: {mse: {mean: 1.080, std: 0.271}, mae: {mean: 1.956, std: 0.242}, dtw: {mean: 0.629, std: 0.103}}
  # Chapter 5, §5.2.2 "Multiple environments", Zero-shot, Table 5.6 (text lines 957-967); the thesis
  # notes the weak_hamstring_0.8+short_hamstring_0.9 row is not representative (the model falls).
  - id: "5.6"
    caption: Comparisons of losses across zero-shot environments for the agent trained by VAIL. The results
      are collected after 2.0e7 training steps. The VAIL framework includes a gradient penalty.
    experiment: zero_shot
    steps: 20000000
    rows:
      - algorithm: vail_gp
        condition: short_hamstring_0.9
        pathological: {mse: {mean: 0.967, std: 0.104}, mae: {mean: 1.917, std: 0.139}, dtw: {mean: 0.258, std: 0.004}}
        corrected: {mse: {mean: 1.004, std: 0.056}, mae: {mean: 1.887, std: 0.054}, dtw: {mean: 0.239, std: 0.037}}
      - algorithm: vail_gp
        condition: weak_hamstring_0.4
        pathological: {mse: {mean: 1.083, std: 0.045}, mae: {mean: 1.942, std: 0.054}, dtw: {mean: 0.334, std: 0.005}}
        corrected: {mse: {mean: 0.971, std: 0.186}, mae: {mean: 1.841, std: 0.237}, dtw: {mean: 0.324, std: 0.047}}
      - algorithm: vail_gp
        condition: weak_hamstring_0.8+short_hamstring_0.9
        pathological: {mse: {mean: 0.230, std: 0.126}, mae: {mean: 0.854, std: 0.315}, dtw: {mean: 0.273, std: 0.082}}
        corrected: {mse: {mean: 0.490, std: 0.193}, mae: {mean: 1.321, std: 0.265}, dtw: {mean: 0.503, std: 0.114}}
      - algorithm: vail_gp
        condition: short_iliopsoas_0.7
        pathological: {mse: {mean: 0.981, std: 0.044}, mae: {mean: 1.860, std: 0.065}, dtw: {mean: 0.252, std: 0.002}}
        corrected: {mse: {mean: 0.914, std: 0.070}, mae: {mean: 1.808, std: 0.085}, dtw: {mean: 0.241, std: 0.024}}
