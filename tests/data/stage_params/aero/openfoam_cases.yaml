# One section from the OpenFOAM v1912 forceCoeffs fixtures of tests/data/openfoam (five angles).
sections:
  - name: box
    B_m: 1.0
    D_m: 0.2
    alpha_s_deg: 0
    openfoam:
      span_m: 0.1
      alpha_by: flow
      function: forceCoeffs1
      wind_dir: [1, 0, 0]
      up_dir: [0, 1, 0]
      reference_point_m: [0, 0, 0]
      average_from_s: 4
      cases:
        - {alpha_deg: -6, dir: ../../openfoam/v1912/alpha_m6}
        - {alpha_deg: -3, dir: ../../openfoam/v1912/alpha_m3}
        - {alpha_deg: 0, dir: ../../openfoam/v1912/alpha_0}
        - {alpha_deg: 3, dir: ../../openfoam/v1912/alpha_3}
        - {alpha_deg: 6, dir: ../../openfoam/v1912/alpha_6}
deck:
  - {section: box, x_m: [0, 1]}
