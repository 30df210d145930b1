# One section from an inline table in body axes, with spreads.
alpha_s_deg: 0.5
sections:
  - name: S
    B_m: 20
    D_m: 3
    axes: body
    table:
      alpha_deg: [-6, -4, -2, 0, 2, 4, 6]
      CH: [1.10, 1.05, 1.01, 1.00, 1.02, 1.06, 1.12]
      CV: [-0.50, -0.33, -0.16, 0.00, 0.16, 0.32, 0.47]
      CM: [-0.10, -0.07, -0.035, 0.0, 0.035, 0.07, 0.10]
      CH_std: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01]
      CV_std: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01]
      CM_std: [0.002, 0.002, 0.002, 0.002, 0.002, 0.002, 0.002]
deck:
  - {section: S, x_m: [0, 500]}
