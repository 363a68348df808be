# Best-locomotion-mode table (Eq. 23), written by `exoter campaign modes`;
# do not edit by hand. blm_as_per_m > 0: normal driving is better.
provenance:
  date: '2026-12-22'
  commit: 8ea5a7b
  command: exoter campaign modes
  protocol:
    terrains:
    - 1
    - 2
    - 3
    - 4
    - 5
    - 6
    slopes_deg:
    - 0.0
    - 3.0
    - 6.0
    - 9.0
    - 12.0
    reps: 5
    duration_s: 17.0
    physics_rate_hz: 500.0
    transport: inprocess
    stuck_speed_mps: 0.002
    drive_model: paper_eq8
terrains:
- id: 1
  sigma: 0.0
  rho: 0.0036
- id: 2
  sigma: 0.0733
  rho: 0.0663
- id: 3
  sigma: 0.1985
  rho: 0.118
- id: 4
  sigma: 0.4764
  rho: 0.2142
- id: 5
  sigma: 0.65
  rho: 0.2474
- id: 6
  sigma: 0.95
  rho: 0.2423
slopes_deg:
- 0.0
- 3.0
- 6.0
- 9.0
- 12.0
cells:
- terrain: 1
  slope_deg: 0.0
  av_nd: 0.17713558540597318
  av_ww: 4.318252879147187
  blm_as_per_m: 4.141117293741214
  best_mode: normal_driving
  nd_slip: 0.0018541663460293956
  speed_nd_mps: 0.07884168330900387
  speed_ww_mps: 0.08049022819973388
  current_nd_a: 0.013965667727332745
  current_ww_a: 0.34757715966671493
- terrain: 1
  slope_deg: 3.0
  av_nd: 3.303590387561182
  av_ww: 5.234519927978262
  blm_as_per_m: 1.9309295404170799
  best_mode: normal_driving
  nd_slip: 0.030549980679110723
  speed_nd_mps: 0.07655524312924622
  speed_ww_mps: 0.07887051206086057
  current_nd_a: 0.25290716531918706
  current_ww_a: 0.41284926711242453
- terrain: 1
  slope_deg: 6.0
  av_nd: 6.639063053805693
  av_ww: 7.325143919453449
  blm_as_per_m: 0.6860808656477557
  best_mode: normal_driving
  nd_slip: 0.06265317960572248
  speed_nd_mps: 0.0740088456562177
  speed_ww_mps: 0.0769695735353483
  current_nd_a: 0.4913493928510029
  current_ww_a: 0.5638132035653818
- terrain: 1
  slope_deg: 9.0
  av_nd: 10.231118025026204
  av_ww: 10.09614255122808
  blm_as_per_m: -0.13497547379812325
  best_mode: wheel_walking
  nd_slip: 0.09812649455735314
  speed_nd_mps: 0.07118629465111223
  speed_ww_mps: 0.0747590072598595
  current_nd_a: 0.7283153823398207
  current_ww_a: 0.7547775942838365
- terrain: 1
  slope_deg: 12.0
  av_nd: 14.142398124579849
  av_ww: 13.557097964732874
  blm_as_per_m: -0.5853001598469749
  best_mode: wheel_walking
  nd_slip: 0.13696104121289515
  speed_nd_mps: 0.06810883184158392
  speed_ww_mps: 0.07220830193597617
  current_nd_a: 0.9632222157037408
  current_ww_a: 0.9789350232130394
- terrain: 2
  slope_deg: 0.0
  av_nd: 2.9009264068357
  av_ww: 4.503927996840125
  blm_as_per_m: 1.6030015900044252
  best_mode: normal_driving
  nd_slip: 0.07332888556541199
  speed_nd_mps: 0.07315600101969615
  speed_ww_mps: 0.07622223604091818
  current_nd_a: 0.21222017517653594
  current_ww_a: 0.34329946288644786
- terrain: 2
  slope_deg: 3.0
  av_nd: 6.607143030572012
  av_ww: 6.350081563394381
  blm_as_per_m: -0.257061467177631
  best_mode: wheel_walking
  nd_slip: 0.134929213057385
  speed_nd_mps: 0.06825608163181625
  speed_ww_mps: 0.07269416757814404
  current_nd_a: 0.4509776940478091
  current_ww_a: 0.46161389330427405
- terrain: 2
  slope_deg: 6.0
  av_nd: 10.93770149070406
  av_ww: 8.996812333756466
  blm_as_per_m: -1.940889156947593
  best_mode: wheel_walking
  nd_slip: 0.20151210993044621
  speed_nd_mps: 0.06296149004771603
  speed_ww_mps: 0.0687437730615961
  current_nd_a: 0.6886539835518525
  current_ww_a: 0.6184748253495232
- terrain: 2
  slope_deg: 9.0
  av_nd: 16.15003264899368
  av_ww: 12.528670797215126
  blm_as_per_m: -3.6213618517785537
  best_mode: wheel_walking
  nd_slip: 0.27336270798415063
  speed_nd_mps: 0.0572501950014422
  speed_ww_mps: 0.06426928913897201
  current_nd_a: 0.9245925184345463
  current_ww_a: 0.8052087659932139
- terrain: 2
  slope_deg: 12.0
  av_nd: 22.6633424508484
  av_ww: 17.204825060560168
  blm_as_per_m: -5.4585173902882325
  best_mode: wheel_walking
  nd_slip: 0.35080667293573436
  speed_nd_mps: 0.051100916705186364
  speed_ww_mps: 0.05913317060517041
  current_nd_a: 1.1581175748419184
  current_ww_a: 1.0173758555382157
- terrain: 3
  slope_deg: 0.0
  av_nd: 5.939536213777706
  av_ww: 5.302518697805517
  blm_as_per_m: -0.6370175159721887
  best_mode: wheel_walking
  nd_slip: 0.19875387773237518
  speed_nd_mps: 0.0631799853764775
  speed_ww_mps: 0.06964537156075548
  current_nd_a: 0.375259811129534
  current_ww_a: 0.3692958849165186
- terrain: 3
  slope_deg: 3.0
  av_nd: 11.073070036362184
  av_ww: 7.591832132033192
  blm_as_per_m: -3.4812379043289923
  best_mode: wheel_walking
  nd_slip: 0.29668009408016865
  speed_nd_mps: 0.055394312010176805
  speed_ww_mps: 0.06419279307423412
  current_nd_a: 0.6133850965047867
  current_ww_a: 0.4873409091059283
- terrain: 3
  slope_deg: 6.0
  av_nd: 18.125658257752878
  av_ww: 10.962158659159535
  blm_as_per_m: -7.163499598593344
  best_mode: wheel_walking
  nd_slip: 0.4034983761839772
  speed_nd_mps: 0.046906440355740465
  speed_ww_mps: 0.05804558616196709
  current_nd_a: 0.85021010797582
  current_ww_a: 0.6363049249713983
- terrain: 3
  slope_deg: 9.0
  av_nd: 28.83850419803646
  av_ww: 16.177989177442896
  blm_as_per_m: -12.660515020593564
  best_mode: wheel_walking
  nd_slip: 0.520400014448186
  speed_nd_mps: 0.0376236210245142
  speed_ww_mps: 0.051047877626676987
  current_nd_a: 1.0850089528607856
  current_ww_a: 0.8258520117758096
- terrain: 3
  slope_deg: 12.0
  av_nd: 47.99124164336719
  av_ww: 24.02685218336107
  blm_as_per_m: -23.96438946000612
  best_mode: wheel_walking
  nd_slip: 0.6489146726858197
  speed_nd_mps: 0.027439393887910092
  speed_ww_mps: 0.043008337134285576
  current_nd_a: 1.3168505826222259
  current_ww_a: 1.0333549589776383
- terrain: 4
  slope_deg: 0.0
  av_nd: 16.544053163024756
  av_ww: 8.8987625549296
  blm_as_per_m: -7.645290608095156
  best_mode: wheel_walking
  nd_slip: 0.47858841854783896
  speed_nd_mps: 0.04091318694782807
  speed_ww_mps: 0.054096252963386306
  current_nd_a: 0.6768699399336382
  current_ww_a: 0.48138971023258154
- terrain: 4
  slope_deg: 3.0
  av_nd: 30.990568043854225
  av_ww: 12.978197253637008
  blm_as_per_m: -18.01237079021722
  best_mode: wheel_walking
  nd_slip: 0.623140950523416
  speed_nd_mps: 0.029488702517882603
  speed_ww_mps: 0.046601536437826774
  current_nd_a: 0.9138716419054163
  current_ww_a: 0.6048039322126684
- terrain: 4
  slope_deg: 6.0
  av_nd: 68.54548582388485
  av_ww: 19.490471956752806
  blm_as_per_m: -49.05501386713204
  best_mode: wheel_walking
  nd_slip: 0.7851792801156979
  speed_nd_mps: 0.016750620888838545
  speed_ww_mps: 0.038453581610794235
  current_nd_a: 1.1481794466771518
  current_ww_a: 0.7494784540218905
- terrain: 4
  slope_deg: 9.0
  av_nd: 532.3560709429813
  av_ww: 32.04718581485619
  blm_as_per_m: -500.3088851281251
  best_mode: wheel_walking
  nd_slip: 0.9682948116425762
  speed_nd_mps: 0.002585999606002248
  speed_ww_mps: 0.028918225832621797
  current_nd_a: 1.3766725897114545
  current_ww_a: 0.9267477566940052
- terrain: 4
  slope_deg: 12.0
  av_nd: .inf
  av_ww: 58.09524581562145
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9934816635354364
  speed_nd_mps: 0.00010191369292405609
  speed_ww_mps: 0.01894894745435472
  current_nd_a: 1.461843196718311
  current_ww_a: 1.1008437603080319
- terrain: 5
  slope_deg: 0.0
  av_nd: 28.837534689887526
  av_ww: 11.006431423529952
  blm_as_per_m: -17.831103266357573
  best_mode: wheel_walking
  nd_slip: 0.6544537671453747
  speed_nd_mps: 0.02703824004428489
  speed_ww_mps: 0.04627104123797401
  current_nd_a: 0.7797161852305715
  current_ww_a: 0.5092790422810873
- terrain: 5
  slope_deg: 3.0
  av_nd: 76.76291122296006
  av_ww: 16.499602146085767
  blm_as_per_m: -60.26330907687429
  best_mode: wheel_walking
  nd_slip: 0.8309452387573169
  speed_nd_mps: 0.013227797056060083
  speed_ww_mps: 0.03797977482773458
  current_nd_a: 1.0154042110896726
  current_ww_a: 0.6266511742555437
- terrain: 5
  slope_deg: 6.0
  av_nd: .inf
  av_ww: 26.396188747689337
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9964164370184306
  speed_nd_mps: 0.00034481798060858796
  speed_ww_mps: 0.028978148621340523
  current_nd_a: 1.2211337072301862
  current_ww_a: 0.764912680567498
- terrain: 5
  slope_deg: 9.0
  av_nd: .inf
  av_ww: 50.43683156806167
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9946339249576364
  speed_nd_mps: 0.0001377188078484587
  speed_ww_mps: 0.018571591474547573
  current_nd_a: 1.2851651328106437
  current_ww_a: 0.936692231152606
- terrain: 5
  slope_deg: 12.0
  av_nd: .inf
  av_ww: 154.84379556502034
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9927974980599817
  speed_nd_mps: -4.427902253121261e-05
  speed_ww_mps: 0.007261484789614353
  current_nd_a: 1.3452015042888992
  current_ww_a: 1.1243958662615496
- terrain: 6
  slope_deg: 0.0
  av_nd: 170.47744469467585
  av_ww: 15.80503678965238
  blm_as_per_m: -154.67240790502348
  best_mode: wheel_walking
  nd_slip: 0.9462878871721057
  speed_nd_mps: 0.004432714055402013
  speed_ww_mps: 0.03178528402056431
  current_nd_a: 0.7556777652271089
  current_ww_a: 0.5023675833145689
- terrain: 6
  slope_deg: 3.0
  av_nd: .inf
  av_ww: 36.673660766511844
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9975597254884839
  speed_nd_mps: 0.00023279114499038766
  speed_ww_mps: 0.017707020948587483
  current_nd_a: 0.8560373461462486
  current_ww_a: 0.6493812794540161
- terrain: 6
  slope_deg: 6.0
  av_nd: .inf
  av_ww: 96.48601312224284
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9951000773403964
  speed_nd_mps: 0.00011089155213175662
  speed_ww_mps: 0.007888033552038086
  current_nd_a: 0.9246366422019265
  current_ww_a: 0.7610849088106386
- terrain: 6
  slope_deg: 9.0
  av_nd: .inf
  av_ww: 309.80329023393324
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9926118139596873
  speed_nd_mps: -3.914771553118854e-05
  speed_ww_mps: 0.002796793146029367
  current_nd_a: 0.9909245846306678
  current_ww_a: 0.8664557187436113
- terrain: 6
  slope_deg: 12.0
  av_nd: .inf
  av_ww: .inf
  blm_as_per_m: .nan
  best_mode: stuck
  nd_slip: 0.9900907405504983
  speed_nd_mps: -0.00023147194264589664
  speed_ww_mps: -0.0005413825237611124
  current_nd_a: 1.054896770456723
  current_ww_a: 0.9565246022501788
