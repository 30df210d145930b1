# wvbi regression baseline: `wvbi regress RESULTS --baseline FILE --update` rewrites the values; tolerances edited here are kept
wvbi_baseline: 1
figures:
  bridge/modes: {value: 84, rel_tol: 0, abs_tol: 0}
  bridge/f1_hz: {value: 0.4551737054056576, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f2_hz: {value: 0.55955925060429346, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f3_hz: {value: 0.62222875944600287, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f4_hz: {value: 0.76053185617538555, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f5_hz: {value: 0.78706557477129668, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f6_hz: {value: 0.91577583989546685, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f7_hz: {value: 0.93730302201611349, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f8_hz: {value: 1.1047954567844018, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f9_hz: {value: 1.1190824640574493, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f10_hz: {value: 1.2251948754903448, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f11_hz: {value: 1.2787104343313467, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f12_hz: {value: 1.3231361646202173, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f13_hz: {value: 1.32680826425904, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f14_hz: {value: 1.342580639837637, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f15_hz: {value: 1.3829707864152236, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f16_hz: {value: 1.413118761827582, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f17_hz: {value: 1.4545669165821768, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f18_hz: {value: 1.456758201732226, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f19_hz: {value: 1.6023343623831061, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f20_hz: {value: 1.6297344768806425, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  road[record=0]/line0_rms_m: {value: 0.015143743107301055, unit: m, rel_tol: 1e-06, abs_tol: 1e-12}
  road[record=0]/line1_rms_m: {value: 0.015167249088469526, unit: m, rel_tol: 1e-06, abs_tol: 1e-12}
  road[record=1]/line0_rms_m: {value: 0.019038182437345171, unit: m, rel_tol: 1e-06, abs_tol: 1e-12}
  road[record=1]/line1_rms_m: {value: 0.018863913078599095, unit: m, rel_tol: 1e-06, abs_tol: 1e-12}
  wind[beta_deg=45,record=0]/points: {value: 110, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=45,record=0]/samples: {value: 10000, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=45,record=0]/u_tot_mean_mps: {value: 16.669003146798403, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=0]/u_tot_std_mps: {value: 2.8303441289270133, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=0]/v_tot_mean_mps: {value: 16.669003146798389, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=0]/v_tot_std_mps: {value: 2.9276500102707632, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=0]/w_tot_mean_mps: {value: -7.9322407228491177e-18, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=0]/w_tot_std_mps: {value: 1.7189623234733864, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=1]/points: {value: 110, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=45,record=1]/samples: {value: 10000, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=45,record=1]/u_tot_mean_mps: {value: 16.669003146798435, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=1]/u_tot_std_mps: {value: 2.9401136992061305, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=1]/v_tot_mean_mps: {value: 16.669003146798396, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=1]/v_tot_std_mps: {value: 3.0416642103735536, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=1]/w_tot_mean_mps: {value: 6.2527760746888819e-18, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=45,record=1]/w_tot_std_mps: {value: 1.7272122907121137, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=0]/points: {value: 110, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=90,record=0]/samples: {value: 10000, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=90,record=0]/u_tot_mean_mps: {value: 23.573530321442107, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=0]/u_tot_std_mps: {value: 3.2129242126839479, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=0]/v_tot_mean_mps: {value: -1.2221335055073723e-17, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=0]/v_tot_std_mps: {value: 2.5407227523914901, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=0]/w_tot_mean_mps: {value: -1.7892757982322524e-18, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=0]/w_tot_std_mps: {value: 1.7153425399231106, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=1]/points: {value: 110, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=90,record=1]/samples: {value: 10000, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=90,record=1]/u_tot_mean_mps: {value: 23.573530321442146, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=1]/u_tot_std_mps: {value: 3.4272421347484427, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=1]/v_tot_mean_mps: {value: 3.1005501196804371e-19, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=1]/v_tot_std_mps: {value: 2.4543446333883465, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=1]/w_tot_mean_mps: {value: -4.1599047439045867e-18, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=90,record=1]/w_tot_std_mps: {value: 1.7153023455177536, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=0]/points: {value: 110, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=135,record=0]/samples: {value: 10000, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=135,record=0]/u_tot_mean_mps: {value: 16.669003146798445, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=0]/u_tot_std_mps: {value: 2.9276498087931615, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=0]/v_tot_mean_mps: {value: -16.669003146798428, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=0]/v_tot_std_mps: {value: 2.8303443103576571, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=0]/w_tot_mean_mps: {value: 4.8058526855046779e-18, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=0]/w_tot_std_mps: {value: 1.7189623642988865, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=1]/points: {value: 110, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=135,record=1]/samples: {value: 10000, rel_tol: 0, abs_tol: 0}
  wind[beta_deg=135,record=1]/u_tot_mean_mps: {value: 16.669003146798428, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=1]/u_tot_std_mps: {value: 3.0416646308722037, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=1]/v_tot_mean_mps: {value: -16.669003146798456, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=1]/v_tot_std_mps: {value: 2.9401136143179842, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=1]/w_tot_mean_mps: {value: -8.6944592939372256e-18, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  wind[beta_deg=135,record=1]/w_tot_std_mps: {value: 1.7272123229063951, unit: m/s, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0035702205525429188, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.010390270891631586, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/eta_o_peak: {value: 0.75933648983705992, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/eta_s_peak: {value: 0.80495402192578991, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/eta_y_peak: {value: 1.0367712927964412, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/lift_off: {value: 1, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/accident: {value: 1, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0037350464040281058, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.011621668664195069, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/eta_o_peak: {value: 0.62820135294837798, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/eta_s_peak: {value: 0.82278617947571309, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/eta_y_peak: {value: 0.9928160933731206, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0061834371815532455, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.014216849074342982, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/eta_o_peak: {value: 0.58883969210749143, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/eta_s_peak: {value: 0.61294816101403449, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/eta_y_peak: {value: 0.89908543550454156, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.005308973136419327, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.015539200124429312, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/eta_o_peak: {value: 0.61442833612479142, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/eta_s_peak: {value: 0.66202882351460102, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/eta_y_peak: {value: 0.797323214752934, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0031621192275522246, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.0099075056349395649, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/eta_o_peak: {value: 0.32104062688194368, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/eta_s_peak: {value: 0.25001734577563534, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/eta_y_peak: {value: 0.42168324846148991, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0035448954666284782, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.010615212549956546, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/eta_o_peak: {value: 0.30609460792841919, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/eta_s_peak: {value: 0.24003018315341004, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/eta_y_peak: {value: 0.51461343687041561, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=45]/records: {value: 2, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_o_mean: {value: 0.69376892139271895, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_o_std: {value: 0.09272654454581318, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_s_mean: {value: 0.8138701007007515, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_s_std: {value: 0.01260923952673757, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_y_mean: {value: 1.014793693084781, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_y_std: {value: 0.031081019580637022, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/accidents: {value: 1, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=45]/lift_offs: {value: 1, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=90]/records: {value: 2, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_o_mean: {value: 0.60163401411614137, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_o_std: {value: 0.018093903706001401, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_s_mean: {value: 0.63748849226431781, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_s_std: {value: 0.034705269279278889, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_y_mean: {value: 0.84820432512873778, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_y_std: {value: 0.071956756362064125, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/accidents: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=90]/lift_offs: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=135]/records: {value: 2, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_o_mean: {value: 0.31356761740518146, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_o_std: {value: 0.010568431353779831, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_s_mean: {value: 0.24502376446452268, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_s_std: {value: 0.0070619904149883264, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_y_mean: {value: 0.46814834266595273, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_y_std: {value: 0.065711566400894858, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/accidents: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=135]/lift_offs: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4]/critical_beta_min_deg: {value: 45, unit: deg, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4]/critical_beta_max_deg: {value: 45, unit: deg, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4]/critical_beta_peak_deg: {value: 45, unit: deg, rel_tol: 0, abs_tol: 0}
  sample_crossing[speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  sample_crossing[speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0035702205525429188, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.010390270891631586, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/eta_o_peak: {value: 0.75933648983705992, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/eta_s_peak: {value: 0.80495402192578991, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/eta_y_peak: {value: 1.0367712927964412, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/lift_off: {value: 1, rel_tol: 0, abs_tol: 0}
  sample_crossing[speed_kmh=-64.4]/accident: {value: 1, rel_tol: 0, abs_tol: 0}
  deck45[record=0]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck45[record=0]/peak_p_max_m: {value: 0.0034400211903967571, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck45[record=0]/peak_h_max_m: {value: 0.0099552665208080017, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck45[record=1]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck45[record=1]/peak_p_max_m: {value: 0.0037294191958307009, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck45[record=1]/peak_h_max_m: {value: 0.011661991244503969, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck90[record=0]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck90[record=0]/peak_p_max_m: {value: 0.005950460752851076, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck90[record=0]/peak_h_max_m: {value: 0.014198358422276736, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck90[record=1]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck90[record=1]/peak_p_max_m: {value: 0.0053266989731934429, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck90[record=1]/peak_h_max_m: {value: 0.021646240073942842, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck135[record=0]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck135[record=0]/peak_p_max_m: {value: 0.003172245688728446, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck135[record=0]/peak_h_max_m: {value: 0.011720837890807067, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck135[record=1]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck135[record=1]/peak_p_max_m: {value: 0.0035373332258652533, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck135[record=1]/peak_h_max_m: {value: 0.010615410603276327, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
