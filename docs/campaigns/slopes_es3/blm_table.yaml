# Best-locomotion-mode table (Eq. 23), written by `exoter campaign modes`;
# do not edit by hand. blm_as_per_m > 0: normal driving is better.
provenance:
  date: '2026-12-22'
  commit: b4400d0
  command: exoter campaign modes
  protocol:
    terrains:
    - 2
    - 3
    - 4
    slopes_deg:
    - 0.0
    - 10.0
    - 15.0
    - 20.0
    reps: 5
    duration_s: 17.0
    physics_rate_hz: 500.0
    transport: inprocess
    stuck_speed_mps: 0.002
    drive_model: physical
terrains:
- id: 2
  sigma: 0.0733
  rho: 0.0663
- id: 3
  sigma: 0.1985
  rho: 0.118
- id: 4
  sigma: 0.4764
  rho: 0.2142
slopes_deg:
- 0.0
- 10.0
- 15.0
- 20.0
cells:
- terrain: 2
  slope_deg: 0.0
  av_nd: 2.8316675218555862
  av_ww: 37.75158840463937
  blm_as_per_m: 34.919920882783785
  best_mode: normal_driving
  nd_slip: 0.07332944507426194
  speed_nd_mps: 0.07315725228000478
  speed_ww_mps: 0.07697469671964748
  current_nd_a: 0.20715701526948505
  current_ww_a: 2.905917068132076
- terrain: 2
  slope_deg: 10.0
  av_nd: 15.446791849249792
  av_ww: 49.752091096765284
  blm_as_per_m: 34.30529924751549
  best_mode: normal_driving
  nd_slip: 0.2985459920011309
  speed_nd_mps: 0.05523143447976146
  speed_ww_mps: 0.06275816547708987
  current_nd_a: 0.8531484719443533
  current_ww_a: 3.1223499658820453
- terrain: 2
  slope_deg: 15.0
  av_nd: 29.99301742948822
  av_ww: 61.229009070137764
  blm_as_per_m: 31.235991640649544
  best_mode: normal_driving
  nd_slip: 0.4342057490252394
  speed_nd_mps: 0.044450577213269414
  speed_ww_mps: 0.05313357971259246
  current_nd_a: 1.3332069371084014
  current_ww_a: 3.2533164341512113
- terrain: 2
  slope_deg: 20.0
  av_nd: 49.630300308951426
  av_ww: 81.09950776079556
  blm_as_per_m: 31.469207451844134
  best_mode: normal_driving
  nd_slip: 0.5875906114229441
  speed_nd_mps: 0.03226170448729367
  speed_ww_mps: 0.0416492679827775
  current_nd_a: 1.6011580821830307
  current_ww_a: 3.3777351320007183
- terrain: 3
  slope_deg: 0.0
  av_nd: 5.7197843548330205
  av_ww: 41.00330713426585
  blm_as_per_m: 35.28352277943283
  best_mode: normal_driving
  nd_slip: 0.19875607439600998
  speed_nd_mps: 0.06317682014515592
  speed_ww_mps: 0.07078013103559166
  current_nd_a: 0.3613577874543624
  current_ww_a: 2.902219451855948
- terrain: 3
  slope_deg: 10.0
  av_nd: 29.354355634883095
  av_ww: 63.281690740473785
  blm_as_per_m: 33.927335105590686
  best_mode: normal_driving
  nd_slip: 0.5618672230392201
  speed_nd_mps: 0.034317717567448426
  speed_ww_mps: 0.04877595885505549
  current_nd_a: 1.0073744860523564
  current_ww_a: 3.0866251438356955
- terrain: 3
  slope_deg: 15.0
  av_nd: 92.023180758607
  av_ww: 95.48575061987432
  blm_as_per_m: 3.462569861267326
  best_mode: normal_driving
  nd_slip: 0.7910297781733533
  speed_nd_mps: 0.01616925610563341
  speed_ww_mps: 0.03350558080883225
  current_nd_a: 1.4879463773409132
  current_ww_a: 3.1993055334862035
- terrain: 3
  slope_deg: 20.0
  av_nd: .inf
  av_ww: 221.16831549003206
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9907005293752478
  speed_nd_mps: -0.00018099873403720358
  speed_ww_mps: 0.01499095973359436
  current_nd_a: 1.8023710895146834
  current_ww_a: 3.3155253118579644
- terrain: 4
  slope_deg: 0.0
  av_nd: 15.684146489162096
  av_ww: 52.59743486221823
  blm_as_per_m: 36.91328837305613
  best_mode: normal_driving
  nd_slip: 0.47858881389801144
  speed_nd_mps: 0.040905304066254186
  speed_ww_mps: 0.05543987684190539
  current_nd_a: 0.6415647811588486
  current_ww_a: 2.9159953109615198
- terrain: 4
  slope_deg: 10.0
  av_nd: .inf
  av_ww: 118.42817552642296
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9945496946002106
  speed_nd_mps: 0.000247827948398812
  speed_ww_mps: 0.02576611035062908
  current_nd_a: 1.262355875283458
  current_ww_a: 3.051433439237484
- terrain: 4
  slope_deg: 15.0
  av_nd: .inf
  av_ww: 472.76500499681185
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9918016035013938
  speed_nd_mps: -0.00017530537581334263
  speed_ww_mps: 0.006640328911771036
  current_nd_a: 1.4641944346173603
  current_ww_a: 3.139315131153908
- terrain: 4
  slope_deg: 20.0
  av_nd: .inf
  av_ww: .inf
  blm_as_per_m: .nan
  best_mode: stuck
  nd_slip: 0.9889033625318083
  speed_nd_mps: -0.0006520747215287172
  speed_ww_mps: -0.004393082556109742
  current_nd_a: 1.4524779674999357
  current_ww_a: 3.242507041697337
