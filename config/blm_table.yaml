# Best-locomotion-mode table (Eq. 23), written by `exoter campaign modes`;
# do not edit by hand. blm_as_per_m > 0: normal driving is better.
provenance:
  date: '2026-12-22'
  commit: bd59ae9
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
    drive_model: physical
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
  av_nd: 0.2987297775665602
  av_ww: 36.25746325238021
  blm_as_per_m: 35.958733474813656
  best_mode: normal_driving
  nd_slip: 0.0018541630165646473
  speed_nd_mps: 0.07885055722940618
  speed_ww_mps: 0.08083179483694439
  current_nd_a: 0.023555009422139832
  current_ww_a: 2.930755830924448
- terrain: 1
  slope_deg: 3.0
  av_nd: 2.868663341968608
  av_ww: 37.780176386447465
  blm_as_per_m: 34.91151304447886
  best_mode: normal_driving
  nd_slip: 0.030551545479898468
  speed_nd_mps: 0.0765566546625848
  speed_ww_mps: 0.07903335614121118
  current_nd_a: 0.2196152688143071
  current_ww_a: 2.985894135427879
- terrain: 1
  slope_deg: 6.0
  av_nd: 6.570061725601463
  av_ww: 39.89680771301867
  blm_as_per_m: 33.326745987417205
  best_mode: normal_driving
  nd_slip: 0.06265296547059103
  speed_nd_mps: 0.07400284770919126
  speed_ww_mps: 0.07695300884719633
  current_nd_a: 0.4862032773196714
  current_ww_a: 3.070179396914816
- terrain: 1
  slope_deg: 9.0
  av_nd: 8.50135873222624
  av_ww: 42.31179197583027
  blm_as_per_m: 33.810433243604024
  best_mode: normal_driving
  nd_slip: 0.09813153539734351
  speed_nd_mps: 0.07117275641823217
  speed_ww_mps: 0.07456049017903014
  current_nd_a: 0.6050651342727493
  current_ww_a: 3.1547879500710594
- terrain: 1
  slope_deg: 12.0
  av_nd: 13.34902106034795
  av_ww: 45.11774649650326
  blm_as_per_m: 31.768725436155307
  best_mode: normal_driving
  nd_slip: 0.13695949218177905
  speed_nd_mps: 0.06808791337966906
  speed_ww_mps: 0.07181626474758263
  current_nd_a: 0.9089069896603492
  current_ww_a: 3.2401880272071963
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
  slope_deg: 3.0
  av_nd: 6.2108307795889734
  av_ww: 40.3219082452385
  blm_as_per_m: 34.11107746564952
  best_mode: normal_driving
  nd_slip: 0.13493177636060044
  speed_nd_mps: 0.06825115874701612
  speed_ww_mps: 0.07326203797393821
  current_nd_a: 0.42389639748858093
  current_ww_a: 2.954065173044315
- terrain: 2
  slope_deg: 6.0
  av_nd: 9.796936878944217
  av_ww: 43.715507959476604
  blm_as_per_m: 33.91857108053239
  best_mode: normal_driving
  nd_slip: 0.2015155710990646
  speed_nd_mps: 0.06295068366463545
  speed_ww_mps: 0.06912335655141291
  current_nd_a: 0.6167238743488184
  current_ww_a: 3.0217626435090303
- terrain: 2
  slope_deg: 9.0
  av_nd: 13.832966542691645
  av_ww: 48.028537002085116
  blm_as_per_m: 34.19557045939347
  best_mode: normal_driving
  nd_slip: 0.27336915849951426
  speed_nd_mps: 0.05723384791036029
  speed_ww_mps: 0.06445501737383225
  current_nd_a: 0.7917139032535161
  current_ww_a: 3.0956801869091413
- terrain: 2
  slope_deg: 12.0
  av_nd: 22.098414430760794
  av_ww: 53.70008080608868
  blm_as_per_m: 31.601666375327884
  best_mode: normal_driving
  nd_slip: 0.3508041356461004
  speed_nd_mps: 0.0510794021881926
  speed_ww_mps: 0.059140662505145936
  current_nd_a: 1.12877379843019
  current_ww_a: 3.1758583554519557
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
  slope_deg: 3.0
  av_nd: 10.359855249150785
  av_ww: 45.21206257771126
  blm_as_per_m: 34.852207328560475
  best_mode: normal_driving
  nd_slip: 0.2966825433391469
  speed_nd_mps: 0.05538654284647495
  speed_ww_mps: 0.06514527226956543
  current_nd_a: 0.5737965666403684
  current_ww_a: 2.94535212649363
- terrain: 3
  slope_deg: 6.0
  av_nd: 16.73458213324962
  av_ww: 51.06426924696934
  blm_as_per_m: 34.329687113719714
  best_mode: normal_driving
  nd_slip: 0.4035015919508691
  speed_nd_mps: 0.0468945912945138
  speed_ww_mps: 0.05875552452617845
  current_nd_a: 0.7847613896232138
  current_ww_a: 3.000307924151687
- terrain: 3
  slope_deg: 9.0
  av_nd: 25.411157354043443
  av_ww: 59.563229697606815
  blm_as_per_m: 34.152072343563376
  best_mode: normal_driving
  nd_slip: 0.5204043135282052
  speed_nd_mps: 0.03760855031670572
  speed_ww_mps: 0.0514507066966164
  current_nd_a: 0.9556767899552694
  current_ww_a: 3.06457026107476
- terrain: 3
  slope_deg: 12.0
  av_nd: 46.99599240630603
  av_ww: 72.72520933870739
  blm_as_per_m: 25.729216932401357
  best_mode: normal_driving
  nd_slip: 0.6489119694709077
  speed_nd_mps: 0.027418453956513565
  speed_ww_mps: 0.043054513794958685
  current_nd_a: 1.288557453932963
  current_ww_a: 3.1311485287146357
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
  slope_deg: 3.0
  av_nd: 28.635315434645012
  av_ww: 61.9966262622234
  blm_as_per_m: 33.36131082757839
  best_mode: normal_driving
  nd_slip: 0.6231418963414109
  speed_nd_mps: 0.029479483470775485
  speed_ww_mps: 0.047615703855122676
  current_nd_a: 0.8441543080360597
  current_ww_a: 2.9520129961187505
- terrain: 4
  slope_deg: 6.0
  av_nd: 62.65265260604573
  av_ww: 76.87010747703732
  blm_as_per_m: 14.217454870991595
  best_mode: normal_driving
  nd_slip: 0.7851831135977732
  speed_nd_mps: 0.016740016848814637
  speed_ww_mps: 0.038937803774720635
  current_nd_a: 1.0488064602481357
  current_ww_a: 2.993153161082565
- terrain: 4
  slope_deg: 9.0
  av_nd: 481.50709795255204
  av_ww: 104.23388907734723
  blm_as_per_m: -377.27320887520483
  best_mode: wheel_walking
  nd_slip: 0.9682925683801036
  speed_nd_mps: 0.002576114457034776
  speed_ww_mps: 0.029134033893863653
  current_nd_a: 1.2404173962004292
  current_ww_a: 3.0367536572686586
- terrain: 4
  slope_deg: 12.0
  av_nd: .inf
  av_ww: 166.23813826555286
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9934796843275135
  speed_nd_mps: 7.550957827163384e-05
  speed_ww_mps: 0.01854674229894642
  current_nd_a: 1.2626451773989062
  current_ww_a: 3.083175910667833
- terrain: 5
  slope_deg: 0.0
  av_nd: 27.21044838505841
  av_ww: 61.7753353556882
  blm_as_per_m: 34.564886970629786
  best_mode: normal_driving
  nd_slip: 0.6544540601090204
  speed_nd_mps: 0.027032617408947947
  speed_ww_mps: 0.04719340490131112
  current_nd_a: 0.7355696407192095
  current_ww_a: 2.9153884143552733
- terrain: 5
  slope_deg: 3.0
  av_nd: 70.88587138625043
  av_ww: 76.53104120770598
  blm_as_per_m: 5.6451698214555535
  best_mode: normal_driving
  nd_slip: 0.8309451977391266
  speed_nd_mps: 0.013221284580748806
  speed_ww_mps: 0.03850262562028865
  current_nd_a: 0.9372022783519759
  current_ww_a: 2.946646027951187
- terrain: 5
  slope_deg: 6.0
  av_nd: .inf
  av_ww: 102.2693198008715
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.996413710726532
  speed_nd_mps: 0.00034270556031661283
  speed_ww_mps: 0.0291240127182529
  current_nd_a: 1.1133303638503642
  current_ww_a: 2.978492970567655
- terrain: 5
  slope_deg: 9.0
  av_nd: .inf
  av_ww: 163.3356236878558
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9946253198002261
  speed_nd_mps: 0.00012685016985903265
  speed_ww_mps: 0.01845943353576809
  current_nd_a: 1.1609599371658479
  current_ww_a: 3.015083089489202
- terrain: 5
  slope_deg: 12.0
  av_nd: .inf
  av_ww: 404.39197274591874
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.99279335266965
  speed_nd_mps: -5.661938379535114e-05
  speed_ww_mps: 0.007558138105220422
  current_nd_a: 1.1530744796833718
  current_ww_a: 3.0564503786561867
- terrain: 6
  slope_deg: 0.0
  av_nd: 160.42523851437335
  av_ww: 90.95755860373652
  blm_as_per_m: -69.46767991063683
  best_mode: wheel_walking
  nd_slip: 0.9462879925890032
  speed_nd_mps: 0.004431154537516675
  speed_ww_mps: 0.031894827575347076
  current_nd_a: 0.7108690235751602
  current_ww_a: 2.901075648340703
- terrain: 6
  slope_deg: 3.0
  av_nd: .inf
  av_ww: 170.65334966197872
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9975582360119756
  speed_nd_mps: 0.00022661652858304267
  speed_ww_mps: 0.017175721777737556
  current_nd_a: 0.78888064386918
  current_ww_a: 2.93109445423311
- terrain: 6
  slope_deg: 6.0
  av_nd: .inf
  av_ww: 349.44350314321986
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.9950952427324383
  speed_nd_mps: 0.00010489095435258838
  speed_ww_mps: 0.008450135210924211
  current_nd_a: 0.8468129015642294
  current_ww_a: 2.9528448501392273
- terrain: 6
  slope_deg: 9.0
  av_nd: .inf
  av_ww: 1143.5862240975707
  blm_as_per_m: -.inf
  best_mode: wheel_walking
  nd_slip: 0.992608699279905
  speed_nd_mps: -4.605962145746042e-05
  speed_ww_mps: 0.0026186788494666604
  current_nd_a: 0.8601059695755536
  current_ww_a: 2.994685057585749
- terrain: 6
  slope_deg: 12.0
  av_nd: .inf
  av_ww: .inf
  blm_as_per_m: .nan
  best_mode: stuck
  nd_slip: 0.990089445493765
  speed_nd_mps: -0.00023947322685029834
  speed_ww_mps: -0.0011793915765237913
  current_nd_a: 1.0198616145869503
  current_ww_a: 3.0313814546635944
