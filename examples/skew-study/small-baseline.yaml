# wvbi regression baseline: `wvbi regress RESULTS --baseline FILE --update` rewrites the values; tolerances edited here are kept
wvbi_baseline: 1
figures:
  bridge/modes: {value: 84, rel_tol: 0, abs_tol: 0}
  bridge/f1_hz: {value: 0.4551737054063571, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f2_hz: {value: 0.55955925060364176, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f3_hz: {value: 0.62222875944634204, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f4_hz: {value: 0.76053185617569197, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f5_hz: {value: 0.78706557477179084, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f6_hz: {value: 0.91577583989545652, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f7_hz: {value: 0.93730302201612969, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f8_hz: {value: 1.1047954567838973, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f9_hz: {value: 1.1190824640575598, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f10_hz: {value: 1.225194875490345, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f11_hz: {value: 1.2787104343318223, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f12_hz: {value: 1.32313616462026, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f13_hz: {value: 1.3268082642592354, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f14_hz: {value: 1.3425806398379072, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f15_hz: {value: 1.3829707864147673, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f16_hz: {value: 1.4131187618267025, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f17_hz: {value: 1.454566916582094, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f18_hz: {value: 1.456758201732226, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f19_hz: {value: 1.6023343623834272, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  bridge/f20_hz: {value: 1.6297344768806425, unit: Hz, rel_tol: 1e-09, abs_tol: 1e-12}
  road[record=0]/line0_rms_m: {value: 0.015143743107301058, unit: m, rel_tol: 1e-06, abs_tol: 1e-12}
  road[record=0]/line1_rms_m: {value: 0.015167249088469528, unit: m, rel_tol: 1e-06, abs_tol: 1e-12}
  road[record=1]/line0_rms_m: {value: 0.019038182437345171, unit: m, rel_tol: 1e-06, abs_tol: 1e-12}
  road[record=1]/line1_rms_m: {value: 0.018863913078599102, unit: m, rel_tol: 1e-06, abs_tol: 1e-12}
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
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0035586065720464356, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.010388251937996813, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/eta_o_peak: {value: 0.75940059123713755, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/eta_s_peak: {value: 0.80498844286307825, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/eta_y_peak: {value: 1.0370421175618596, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/lift_off: {value: 1, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=0,speed_kmh=-64.4]/accident: {value: 1, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0037479612142322458, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.011556940309804328, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/eta_o_peak: {value: 0.62820917809128685, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/eta_s_peak: {value: 0.82278666267448652, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/eta_y_peak: {value: 0.99320227952191964, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=45,record=1,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0061654518076425724, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.01448859283384827, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/eta_o_peak: {value: 0.58880736000685663, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/eta_s_peak: {value: 0.613106009683969, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/eta_y_peak: {value: 0.89932239561945315, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=0,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0052232970634916529, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.015569249838146965, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/eta_o_peak: {value: 0.61442499816316343, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/eta_s_peak: {value: 0.66202890689073635, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/eta_y_peak: {value: 0.7973155773420767, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=90,record=1,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0031964564608727027, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.0098895748402124794, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/eta_o_peak: {value: 0.32104098402330383, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/eta_s_peak: {value: 0.25030359775390854, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/eta_y_peak: {value: 0.41747781070522855, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=0,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0035628639358065307, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.010687308487995557, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/eta_o_peak: {value: 0.30603104475508158, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/eta_s_peak: {value: 0.2401216620446131, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/eta_y_peak: {value: 0.51456059915949937, rel_tol: 1e-06, abs_tol: 1e-09}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/lift_off: {value: 0, rel_tol: 0, abs_tol: 0}
  crossing[beta_deg=135,record=1,speed_kmh=-64.4]/accident: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=45]/records: {value: 2, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_o_mean: {value: 0.6938048846642122, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_o_std: {value: 0.092766337868877002, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_s_mean: {value: 0.81388755276878233, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_s_std: {value: 0.012585241921695548, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_y_mean: {value: 1.0151221985418897, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/eta_y_std: {value: 0.030999446764161508, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=45]/accidents: {value: 1, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=45]/lift_offs: {value: 1, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=90]/records: {value: 2, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_o_mean: {value: 0.60161617908501008, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_o_std: {value: 0.018114405658307783, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_s_mean: {value: 0.63756745828735273, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_s_std: {value: 0.034593712370197593, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_y_mean: {value: 0.84831898648076498, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/eta_y_std: {value: 0.072129712931196743, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=90]/accidents: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=90]/lift_offs: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=135]/records: {value: 2, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_o_mean: {value: 0.31353601438919271, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_o_std: {value: 0.010613629841758197, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_s_mean: {value: 0.24521262989926082, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_s_std: {value: 0.0071997157856482589, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_y_mean: {value: 0.46601920493236393, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/eta_y_std: {value: 0.068647898052513964, rel_tol: 1e-06, abs_tol: 1e-09}
  risk[speed_kmh=-64.4][beta_deg=135]/accidents: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4][beta_deg=135]/lift_offs: {value: 0, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4]/critical_beta_min_deg: {value: 45, unit: deg, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4]/critical_beta_max_deg: {value: 45, unit: deg, rel_tol: 0, abs_tol: 0}
  risk[speed_kmh=-64.4]/critical_beta_peak_deg: {value: 45, unit: deg, rel_tol: 0, abs_tol: 0}
  sample_crossing[speed_kmh=-64.4]/steps: {value: 7799, rel_tol: 0, abs_tol: 0}
  sample_crossing[speed_kmh=-64.4]/node10625_peak_uy_m: {value: 0.0035586065720464356, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/node10625_peak_uz_m: {value: 0.010388251937996813, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/eta_o_peak: {value: 0.75940059123713755, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/eta_s_peak: {value: 0.80498844286307825, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/eta_y_peak: {value: 1.0370421175618596, rel_tol: 1e-06, abs_tol: 1e-09}
  sample_crossing[speed_kmh=-64.4]/lift_off: {value: 1, rel_tol: 0, abs_tol: 0}
  sample_crossing[speed_kmh=-64.4]/accident: {value: 1, rel_tol: 0, abs_tol: 0}
  deck45[record=0]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck45[record=0]/peak_p_max_m: {value: 0.0034207035069692697, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck45[record=0]/peak_h_max_m: {value: 0.0099612962573462221, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck45[record=1]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck45[record=1]/peak_p_max_m: {value: 0.0037421091153205816, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck45[record=1]/peak_h_max_m: {value: 0.011596905943089007, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck90[record=0]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck90[record=0]/peak_p_max_m: {value: 0.0059350675189617282, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck90[record=0]/peak_h_max_m: {value: 0.01447488758100564, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck90[record=1]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck90[record=1]/peak_p_max_m: {value: 0.0053091733409664178, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck90[record=1]/peak_h_max_m: {value: 0.021653981509268855, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck135[record=0]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck135[record=0]/peak_p_max_m: {value: 0.0032099713417226795, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck135[record=0]/peak_h_max_m: {value: 0.011727857390901075, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck135[record=1]/envelope_nodes: {value: 1287, rel_tol: 0, abs_tol: 0}
  deck135[record=1]/peak_p_max_m: {value: 0.0035535840701504838, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
  deck135[record=1]/peak_h_max_m: {value: 0.010687864947009828, unit: m, rel_tol: 1e-06, abs_tol: 1e-09}
