# Best-locomotion-mode table (Eq. 23), written by `exoter campaign modes`;
# do not edit by hand. blm_as_per_m > 0: normal driving is better.
provenance:
  date: '2026-12-14'
  commit: 48ce1b4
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
  av_nd: 0.428917040166921
  av_ww: 68.71543588870283
  blm_as_per_m: 68.2865188485359
  best_mode: normal_driving
  nd_slip: 0.0018541680156421547
  speed_nd_mps: 0.07885076761652479
  speed_ww_mps: 0.08068126643789778
  current_nd_a: 0.027602557767351443
  current_ww_a: 4.520838690407828
- terrain: 1
  slope_deg: 3.0
  av_nd: 3.540871629625188
  av_ww: 71.42137682126786
  blm_as_per_m: 67.88050519164267
  best_mode: normal_driving
  nd_slip: 0.030549980321095217
  speed_nd_mps: 0.07655972824457487
  speed_ww_mps: 0.0790008011017702
  current_nd_a: 0.264730659423308
  current_ww_a: 4.598001536834873
- terrain: 1
  slope_deg: 6.0
  av_nd: 6.88456699605496
  av_ww: 74.71400545348683
  blm_as_per_m: 67.82943845743188
  best_mode: normal_driving
  nd_slip: 0.06265317943841905
  speed_nd_mps: 0.07400874042206221
  speed_ww_mps: 0.07699192141044653
  current_nd_a: 0.5030068002424896
  current_ww_a: 4.704878410459771
- terrain: 1
  slope_deg: 9.0
  av_nd: 10.487086566994034
  av_ww: 78.56726459784448
  blm_as_per_m: 68.08017803085045
  best_mode: normal_driving
  nd_slip: 0.09812649372205481
  speed_nd_mps: 0.07118146935375705
  speed_ww_mps: 0.07463368909383682
  current_nd_a: 0.7398224553850844
  current_ww_a: 4.823170802922709
- terrain: 1
  slope_deg: 12.0
  av_nd: 14.411392993159618
  av_ww: 83.0628612380145
  blm_as_per_m: 68.65146824485488
  best_mode: normal_driving
  nd_slip: 0.13696103590574854
  speed_nd_mps: 0.06809903799098352
  speed_ww_mps: 0.07186469200816692
  current_nd_a: 0.9745849630246173
  current_ww_a: 4.931130251911563
- terrain: 2
  slope_deg: 0.0
  av_nd: 3.14684091239143
  av_ww: 70.92004255848136
  blm_as_per_m: 67.77320164608993
  best_mode: normal_driving
  nd_slip: 0.07332888561529671
  speed_nd_mps: 0.07316072555502884
  speed_ww_mps: 0.07772217456323978
  current_nd_a: 0.22389635723213935
  current_ww_a: 4.5442187065003
- terrain: 2
  slope_deg: 3.0
  av_nd: 6.8703024959333066
  av_ww: 75.32152862469226
  blm_as_per_m: 68.45122612875896
  best_mode: normal_driving
  nd_slip: 0.1349292117906615
  speed_nd_mps: 0.0682569938691529
  speed_ww_mps: 0.07399128662123713
  current_nd_a: 0.46246300504804444
  current_ww_a: 4.599659301173482
- terrain: 2
  slope_deg: 6.0
  av_nd: 11.22323983664665
  av_ww: 81.11632876265897
  blm_as_per_m: 69.89308892601231
  best_mode: normal_driving
  nd_slip: 0.20151210901860103
  speed_nd_mps: 0.06295864073727062
  speed_ww_mps: 0.06981702693984874
  current_nd_a: 0.699963819074943
  current_ww_a: 4.678834510293297
- terrain: 2
  slope_deg: 9.0
  av_nd: 16.465085587827183
  av_ww: 88.60974426704715
  blm_as_per_m: 72.14465867921996
  best_mode: normal_driving
  nd_slip: 0.273362703033719
  speed_nd_mps: 0.0572437795814031
  speed_ww_mps: 0.06505170358046894
  current_nd_a: 0.9357354720696052
  current_ww_a: 4.771998127514701
- terrain: 2
  slope_deg: 12.0
  av_nd: 23.018554205975484
  av_ww: 98.45481156821286
  blm_as_per_m: 75.43625736223737
  best_mode: normal_driving
  nd_slip: 0.3508066549249122
  speed_nd_mps: 0.05109112199015843
  speed_ww_mps: 0.059602936882785194
  current_nd_a: 1.1691037915599094
  current_ww_a: 4.867895562250379
- terrain: 3
  slope_deg: 0.0
  av_nd: 6.222614724783161
  av_ww: 76.92875034577449
  blm_as_per_m: 70.70613562099133
  best_mode: normal_driving
  nd_slip: 0.1987538777151531
  speed_nd_mps: 0.06318231430898591
  speed_ww_mps: 0.07154773989340282
  current_nd_a: 0.3867257787786059
  current_ww_a: 4.538379390046009
- terrain: 3
  slope_deg: 3.0
  av_nd: 11.395592752139773
  av_ww: 84.1317865066806
  blm_as_per_m: 72.73619375454082
  best_mode: normal_driving
  nd_slip: 0.2966800939751253
  speed_nd_mps: 0.05539363827912379
  speed_ww_mps: 0.06590610440237823
  current_nd_a: 0.6246571067846585
  current_ww_a: 4.573487850635867
- terrain: 3
  slope_deg: 6.0
  av_nd: 18.50750247008741
  av_ww: 94.56797115009122
  blm_as_per_m: 76.06046868000382
  best_mode: normal_driving
  nd_slip: 0.40349837391499055
  speed_nd_mps: 0.04690283767508156
  speed_ww_mps: 0.05944858323336416
  current_nd_a: 0.8613160422026411
  current_ww_a: 4.640042103145975
- terrain: 3
  slope_deg: 9.0
  av_nd: 29.317630904555593
  av_ww: 109.749544996191
  blm_as_per_m: 80.4319140916354
  best_mode: normal_driving
  nd_slip: 0.5204000091573965
  speed_nd_mps: 0.03761743398667992
  speed_ww_mps: 0.05205308904973194
  current_nd_a: 1.0959647786419349
  current_ww_a: 4.717803321209685
- terrain: 3
  slope_deg: 12.0
  av_nd: 48.66747531190417
  av_ww: 133.27373604994818
  blm_as_per_m: 84.60626073804401
  best_mode: normal_driving
  nd_slip: 0.6489146499822194
  speed_nd_mps: 0.027426819559905648
  speed_ww_mps: 0.04358010202540679
  current_nd_a: 1.3277546670316955
  current_ww_a: 4.802890229992466
- terrain: 4
  slope_deg: 0.0
  av_nd: 16.979094044495447
  av_ww: 98.14886473597136
  blm_as_per_m: 81.16977069147592
  best_mode: normal_driving
  nd_slip: 0.4785884167525519
  speed_nd_mps: 0.04091240980062087
  speed_ww_mps: 0.05625414327627848
  current_nd_a: 0.6880314775602893
  current_ww_a: 4.559989809933095
- terrain: 4
  slope_deg: 3.0
  av_nd: 31.5948314074897
  av_ww: 114.66743166052711
  blm_as_per_m: 83.07260025303742
  best_mode: normal_driving
  nd_slip: 0.6231409469365092
  speed_nd_mps: 0.02948670027097789
  speed_ww_mps: 0.048534244324108536
  current_nd_a: 0.9248517577351685
  current_ww_a: 4.59393666795344
- terrain: 4
  slope_deg: 6.0
  av_nd: 69.62666079588818
  av_ww: 141.89362233479625
  blm_as_per_m: 72.26696153890806
  best_mode: normal_driving
  nd_slip: 0.785179277455178
  speed_nd_mps: 0.01674575524272815
  speed_ww_mps: 0.03966077037016547
  current_nd_a: 1.1590265035392164
  current_ww_a: 4.644434618117259
- terrain: 4
  slope_deg: 9.0
  av_nd: 540.9280098546953
  av_ww: 190.90614843950146
  blm_as_per_m: -350.0218614151939
  best_mode: wheel_walking
  nd_slip: 0.9682942565209853
  speed_nd_mps: 0.0025779653846578535
  speed_ww_mps: 0.029845757302245694
  current_nd_a: 1.387412496313069
  current_ww_a: 4.702328705306041
- terrain: 4
  slope_deg: 12.0
  av_nd: .inf
  av_ww: 308.4685125070217
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9934915259791112
  speed_nd_mps: 5.006160142589979e-05
  speed_ww_mps: 0.018728204478653362
  current_nd_a: 1.4730440005571084
  current_ww_a: 4.770826894673648
- terrain: 5
  slope_deg: 0.0
  av_nd: 29.494639521005972
  av_ww: 115.0240405592994
  blm_as_per_m: 85.52940103829343
  best_mode: normal_driving
  nd_slip: 0.6544537680976124
  speed_nd_mps: 0.02703910681369091
  speed_ww_mps: 0.048100393968155214
  current_nd_a: 0.7908202883868508
  current_ww_a: 4.579292601345221
- terrain: 5
  slope_deg: 3.0
  av_nd: 78.11896476161786
  av_ww: 141.03701989070103
  blm_as_per_m: 62.91805512908317
  best_mode: normal_driving
  nd_slip: 0.8309452376218399
  speed_nd_mps: 0.013226011753978634
  speed_ww_mps: 0.039501391502502876
  current_nd_a: 1.0263641193972084
  current_ww_a: 4.6101348750122515
- terrain: 5
  slope_deg: 6.0
  av_nd: .inf
  av_ww: 188.07104496515544
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9964165285457453
  speed_nd_mps: 0.00034262501180940024
  speed_ww_mps: 0.029906718377845542
  current_nd_a: 1.2319632250743615
  current_ww_a: 4.650107573596048
- terrain: 5
  slope_deg: 9.0
  av_nd: .inf
  av_ww: 296.5617992298514
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9946379885733819
  speed_nd_mps: 0.00010583998814919847
  speed_ww_mps: 0.019182662882368803
  current_nd_a: 1.2962824077880424
  current_ww_a: 4.6990984020658795
- terrain: 5
  slope_deg: 12.0
  av_nd: .inf
  av_ww: 828.7757302770112
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9928023360340512
  speed_nd_mps: -6.979674845826121e-05
  speed_ww_mps: 0.006958804667747595
  current_nd_a: 1.3562365205611389
  current_ww_a: 4.765935425745549
- terrain: 6
  slope_deg: 0.0
  av_nd: 174.5270313551693
  av_ww: 165.4612402562636
  blm_as_per_m: -9.065791098905692
  best_mode: wheel_walking
  nd_slip: 0.9462878896338841
  speed_nd_mps: 0.004432421198480687
  speed_ww_mps: 0.033477436899283064
  current_nd_a: 0.7669070595549807
  current_ww_a: 4.594341863461781
- terrain: 6
  slope_deg: 3.0
  av_nd: .inf
  av_ww: 301.14127641029626
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9975604702006745
  speed_nd_mps: 0.00021178760825239082
  speed_ww_mps: 0.018584042040028625
  current_nd_a: 0.8673521167149518
  current_ww_a: 4.637056087680148
- terrain: 6
  slope_deg: 6.0
  av_nd: .inf
  av_ww: 751.8309698906554
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9951014513004861
  speed_nd_mps: 8.954260780966968e-05
  speed_ww_mps: 0.007519387392006363
  current_nd_a: 0.9359282983067873
  current_ww_a: 4.6787792601993035
- terrain: 6
  slope_deg: 9.0
  av_nd: .inf
  av_ww: .inf
  blm_as_per_m: .nan
  best_mode: stuck
  nd_slip: 0.9926138682472156
  speed_nd_mps: -5.475704953845304e-05
  speed_ww_mps: 0.0018643523483081203
  current_nd_a: 1.0021439538652834
  current_ww_a: 4.717537604037339
- terrain: 6
  slope_deg: 12.0
  av_nd: .inf
  av_ww: .inf
  blm_as_per_m: .nan
  best_mode: stuck
  nd_slip: 0.9900937133186785
  speed_nd_mps: -0.0002397162579677779
  speed_ww_mps: -0.0021264710122690907
  current_nd_a: 1.0660393552934173
  current_ww_a: 4.756073994632003
