# The same fixtures averaged over their last seconds, in a fixed-flow rotated-geometry reading.
sections:
  - name: box
    B_m: 1.0
    D_m: 0.2
    alpha_s_deg: 0
    openfoam:
      span_m: 0.1
      alpha_by: flow
      average_last_s: 6
      cases:
        - {alpha_deg: -6, dir: ../../openfoam/v1912/alpha_m6}
        - {alpha_deg: -3, dir: ../../openfoam/v1912/alpha_m3}
        - {alpha_deg: 0, dir: ../../openfoam/v1912/alpha_0}
        - {alpha_deg: 3, dir: ../../openfoam/v1912/alpha_3}
        - {alpha_deg: 6, dir: ../../openfoam/v1912/alpha_6}
deck:
  - {section: box, node_set: DECK}
