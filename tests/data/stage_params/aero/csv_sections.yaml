# Two sections from a CSV table, laid by x ranges with interpolation.
alpha_s_deg: 0
slope: {half_width_deg: 4, degree: 2}
curve_samples: 101
sections:
  - {name: A, B_m: 25.0, D_m: 4.0, csv: section_A.csv, slope: {half_width_deg: 3, degree: 1}}
  - {name: C, B_m: 25.0, D_m: 12.0, csv: section_A.csv, alpha_s_deg: 1, slope: {half_width_deg: 5, degree: 3}}
deck:
  - {section: A, to: C, x_m: [100, 200]}
  - {section: A, x_m: [0, 1000]}
