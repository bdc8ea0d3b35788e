# F-16 (Stevens & Lewis data), polynomial aerodynamics identified by MOF, alpha -10..45 deg, beta +-30 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py f16   (about 44 s)
# Identified from the reference table model 'f16-tables' (data in ../shared/data,
# not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward
# selection, fewest terms meeting an error budget per part); parts the stall makes too
# nonlinear for one polynomial are Gaussian-blended in alpha (pieces fitted in alpha-c_i).
# Validity box (rad; rates non-dimensional): alpha [-0.1745, 0.7854], beta [-0.5236, 0.5236], p_hat [-0.1, 0.1], q_hat [-0.05, 0.05], r_hat [-0.1, 0.1], elevator [-0.4363, 0.4363], aileron [-0.3752, 0.3752], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 0.55 %, 416 terms, cond 13  (static:b123, elevator:b263, q_hat:b30)
#   CY: 1.13 %, 26 terms, cond 8  (static:p1, aileron:p1, rudder:p1, p_hat:p2, r_hat:b21)
#   CZ: 0.13 %, 104 terms, cond 10  (static:b80, elevator:p1, q_hat:b23)
#   Cl: 4.00 %, 355 terms, cond 2021  (static:b156, aileron:b83, rudder:b85, p_hat:p4, r_hat:b27)
#   Cm: 0.62 %, 388 terms, cond 19  (static:b105, elevator:b256, q_hat:b27)
#   Cn: 4.91 %, 415 terms, cond 10463  (static:b167, aileron:b111, rudder:b110, p_hat:p7, r_hat:b20)
# Total 1704 terms. Mass, geometry, effectors and engines as in the reference
# model; sign conventions and limits as there (see its provenance).
schema: upsetlab.aircraft/1
name: f16
description: F-16 (Stevens & Lewis data), polynomial aerodynamics identified by MOF
provenance: 'Identified by upsetlab scripts/build_models.py from the reference model ''f16_tables'' (f16_stevens_lewis/stevens_lewis_f16_tables.txt
  (numbers from stanleybak/AeroBenchVVPython, transcribing Stevens & Lewis App. A; data from Nguyen et
  al., NASA TP-1538, 1979). Typos corrected (after Morelli): DAMP CYp at alpha=45 deg: -2.27 -> -0.227;
  DAMP Cmq at alpha=-5 deg: -0.54 -> -5.4. Tables interpolate linearly and extrapolate linearly beyond
  their edges, as the book''s Fortran; the book''s cg-transfer terms CZ*(xcgr-xcg) and -CY*(xcgr-xcg)*cbar/b
  are left to the equations of motion.)'
units: {system: US, angles: rad}
mass:
  mass: 636.94
  inertia: {Ixx: 9496.0, Iyy: 55814.0, Izz: 63100.0, Ixy: 0.0, Ixz: 982.0, Iyz: 0.0}
  cg: [-3.9619999999999997, 0.0, 0.0]
geometry:
  S: 300.0
  b: 30.0
  cbar: 11.32
  moment_reference: [-3.9619999999999997, 0.0, 0.0]
  mac_leading_edge_x: 0.0
effectors:
- name: throttle
  unit: none
  min: 0.0
  max: 1.0
  sign_convention: throttle lever 0 (idle) .. 1 (max afterburner)
  state: {mode: nominal}
- name: elevator
  unit: angle
  min: -0.4363323129985824
  max: 0.4363323129985824
  sign_convention: trailing edge down positive (nose-down pitching moment)
  state: {mode: nominal}
- name: aileron
  unit: angle
  min: -0.3752457891787809
  max: 0.3752457891787809
  sign_convention: 'right aileron trailing edge down (left up) positive: negative rolling moment (left
    wing down)'
  state: {mode: nominal}
- name: rudder
  unit: angle
  min: -0.5235987755982988
  max: 0.5235987755982988
  sign_convention: 'trailing edge left positive: negative yawing moment (nose left)'
  state: {mode: nominal}
engines:
- name: engine
  position: [-3.9619999999999997, 0.0, 0.0]
  orientation: [0.0, 0.0, 0.0]
  thrust:
    kind: table
    control: throttle
    power_map:
    - [0.0, 0.77, 1.0]
    - [0.0, 50.0, 100.0]
    power: [0.0, 50.0, 100.0]
    altitude: [0.0, 10000.0, 20000.0, 30000.0, 40000.0, 50000.0]
    mach: [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
    thrust:
    - - [1060.0, 635.0, 60.0, -1020.0, -2700.0, -3600.0]
      - [670.0, 425.0, 25.0, -170.0, -1900.0, -1400.0]
      - [880.0, 690.0, 345.0, -300.0, -1300.0, -595.0]
      - [1140.0, 1010.0, 755.0, 350.0, -247.0, -342.0]
      - [1500.0, 1330.0, 1130.0, 910.0, 600.0, -200.0]
      - [1860.0, 1700.0, 1525.0, 1360.0, 1100.0, 700.0]
    - - [12680.0, 12680.0, 12610.0, 12640.0, 12390.0, 11680.0]
      - [9150.0, 9150.0, 9312.0, 9839.0, 10176.0, 9848.0]
      - [6200.0, 6313.0, 6610.0, 7090.0, 7750.0, 8050.0]
      - [3950.0, 4040.0, 4290.0, 4660.0, 5320.0, 6100.0]
      - [2450.0, 2470.0, 2600.0, 2840.0, 3250.0, 3800.0]
      - [1400.0, 1400.0, 1560.0, 1660.0, 1930.0, 2310.0]
    - - [20000.0, 21420.0, 22700.0, 24240.0, 26070.0, 28886.0]
      - [15000.0, 15700.0, 16860.0, 18910.0, 21075.0, 23319.0]
      - [10800.0, 11225.0, 12250.0, 13760.0, 15975.0, 18300.0]
      - [7000.0, 7323.0, 8154.0, 9285.0, 11115.0, 13484.0]
      - [4000.0, 4435.0, 5000.0, 5700.0, 6860.0, 8642.0]
      - [2500.0, 2600.0, 2835.0, 3215.0, 3950.0, 5057.0]
    lag: {kind: stevens-lewis}
    extrapolation: linear
  angular_momentum: 160.0
  state: nominal
aerodynamics:
  axes: body
  moment_axes: body
  coefficients:
    CX:
    - kind: blended
      name: CX_static
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.018321421034413084
          powers: {}
        - coefficient: 0.018604388101908637
          powers: {alpha: 1}
        - coefficient: -0.014297101737010253
          powers: {alpha: 2}
      - - coefficient: -0.020771565502340803
          powers: {}
        - coefficient: -0.003983445339698543
          powers: {alpha: 1}
        - coefficient: 0.055405841790120425
          powers: {alpha: 2}
        - coefficient: 3.530329582866317e-08
          powers: {beta: 2}
        - coefficient: -2.5054956747030154e-07
          powers: {beta: 4}
        - coefficient: 5.015792219171367e-07
          powers: {beta: 6}
        - coefficient: 1.2030684156534485e-06
          powers: {alpha: 1, beta: 2}
        - coefficient: 9.527535113008485e-06
          powers: {alpha: 2, beta: 2}
        - coefficient: 1.5816698350457075e-05
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.00011648952532195242
          powers: {alpha: 2, beta: 6}
        - coefficient: -8.200098539913335e-06
          powers: {alpha: 1, beta: 4}
        - coefficient: -6.261609787780762e-05
          powers: {alpha: 2, beta: 4}
      - - coefficient: -0.020812605266842588
          powers: {}
        - coefficient: 0.18822062920489444
          powers: {alpha: 1}
        - coefficient: 0.07275440946042683
          powers: {alpha: 2}
        - coefficient: -8.129723073577323e-08
          powers: {beta: 2}
        - coefficient: 6.111911386061151e-07
          powers: {beta: 4}
        - coefficient: -4.604902384063631e-05
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.0007047839878828168
          powers: {alpha: 2, beta: 4}
        - coefficient: 6.045215303714463e-06
          powers: {alpha: 1, beta: 2}
        - coefficient: -9.123932394923156e-05
          powers: {alpha: 2, beta: 2}
        - coefficient: -1.2841981738146153e-06
          powers: {beta: 6}
        - coefficient: 9.775851184144402e-05
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.0015123075382597363
          powers: {alpha: 2, beta: 6}
      - - coefficient: -0.03726500597123467
          powers: {}
        - coefficient: 0.3705733829443669
          powers: {alpha: 1}
        - coefficient: 0.16271701428886315
          powers: {alpha: 2}
        - coefficient: 1.562484800344951e-05
          powers: {beta: 2}
        - coefficient: -0.00028905607383325775
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.00012897854770989466
          powers: {beta: 4}
        - coefficient: 0.0023912491625076287
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.00029022648037564284
          powers: {beta: 6}
        - coefficient: -0.005388638925544805
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.010889472030552447
          powers: {alpha: 2, beta: 4}
        - coefficient: 0.001313739073584873
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.024571710815517383
          powers: {alpha: 2, beta: 6}
      - - coefficient: -0.09247259431913461
          powers: {}
        - coefficient: 0.7211559659100999
          powers: {alpha: 1}
        - coefficient: -0.03878990056008953
          powers: {alpha: 2}
        - coefficient: -0.0006790685476849097
          powers: {beta: 2}
        - coefficient: 0.006570979615190445
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.015773825921218905
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.0057213070468365235
          powers: {beta: 4}
        - coefficient: -0.05539030486539534
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.13303848033113627
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.013046251526377645
          powers: {beta: 6}
        - coefficient: 0.1263446857436613
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.30355795853010653
          powers: {alpha: 2, beta: 6}
      - - coefficient: -0.024085373197258127
          powers: {}
        - coefficient: 0.49534877805537325
          powers: {alpha: 1}
        - coefficient: -0.17427652245419809
          powers: {alpha: 2}
        - coefficient: 0.0033273767844900475
          powers: {beta: 2}
        - coefficient: -0.029459876327767212
          powers: {beta: 4}
        - coefficient: 0.06910819118639877
          powers: {beta: 6}
        - coefficient: -0.45181712396578466
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.7347139143543912
          powers: {alpha: 2, beta: 6}
        - coefficient: -0.02164068818740627
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.03499001943861566
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.19224840316493055
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.31199151016521137
          powers: {alpha: 2, beta: 4}
      - - coefficient: 0.11361945919169608
          powers: {}
        - coefficient: 0.048907844385485386
          powers: {alpha: 1}
        - coefficient: -0.024851285702373254
          powers: {alpha: 2}
        - coefficient: -0.02830473404932045
          powers: {beta: 4}
        - coefficient: 0.14916855923358094
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.19567929310177057
          powers: {alpha: 2, beta: 4}
        - coefficient: 0.04193399505466585
          powers: {beta: 6}
        - coefficient: -0.22268413345130106
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.2939638977179739
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.005340235214142208
          powers: {beta: 2}
        - coefficient: -0.027995413612950507
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.036562281815056115
          powers: {alpha: 2, beta: 2}
      - - coefficient: 0.01848014592752658
          powers: {}
        - coefficient: 0.24445362009405883
          powers: {alpha: 1}
        - coefficient: 0.026884634156584684
          powers: {alpha: 2}
        - coefficient: 0.09397899857305939
          powers: {beta: 4}
        - coefficient: -0.3964432417226523
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.4176123284560629
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.1281771240822786
          powers: {beta: 6}
        - coefficient: 0.5418118588478964
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.5720221234791445
          powers: {alpha: 2, beta: 6}
        - coefficient: -0.01869691973601767
          powers: {beta: 2}
        - coefficient: 0.07877567384795855
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.08287124657708432
          powers: {alpha: 2, beta: 2}
      - - coefficient: 0.07958558255652898
          powers: {}
        - coefficient: 0.1936907893261983
          powers: {alpha: 1}
        - coefficient: -0.09936916152694492
          powers: {alpha: 2}
        - coefficient: 0.03990895508639284
          powers: {beta: 2}
        - coefficient: -0.13953163312924113
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.12175878707062275
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.36513168532209034
          powers: {beta: 6}
        - coefficient: -0.22537041631939658
          powers: {beta: 4}
        - coefficient: -1.274062060876593
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.109289868295303
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.7872028581866358
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.6862000681876153
          powers: {alpha: 2, beta: 4}
      - - coefficient: 0.17360006126215485
          powers: {}
        - coefficient: 0.020904958256724674
          powers: {alpha: 1}
        - coefficient: -0.06839584399579147
          powers: {alpha: 2}
        - coefficient: 0.029487426961034093
          powers: {beta: 2}
        - coefficient: -0.24510368467197635
          powers: {beta: 4}
        - coefficient: -0.08966134145048171
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.06801176514288175
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.5459521099128725
          powers: {beta: 6}
        - coefficient: -1.6698411939310722
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.2749175582294947
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.7480184578783928
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.5697225761284066
          powers: {alpha: 2, beta: 4}
      - - coefficient: 0.27112395558204927
          powers: {}
        - coefficient: -0.14259564809036251
          powers: {alpha: 1}
        - coefficient: -0.034271246316411805
          powers: {alpha: 2}
        - coefficient: 0.07301444359306956
          powers: {beta: 2}
        - coefficient: -0.1961524329921868
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.3314199368734352
          powers: {beta: 4}
        - coefficient: 0.3759352393052472
          powers: {beta: 6}
        - coefficient: 0.13158133214737636
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.8919920026193674
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.5994049429281998
          powers: {alpha: 2, beta: 4}
        - coefficient: -1.015751816773139
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.6850910061134015
          powers: {alpha: 2, beta: 6}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: blended
      name: CX_elevator
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.23320511565125143
          powers: {elevator: 2}
        - coefficient: 0.011551401001135221
          powers: {elevator: 1}
        - coefficient: -0.43480389972677913
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.0012294303397358455
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.008767762356886774
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.03495218521858888
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.00543644256575656
          powers: {elevator: 2}
        - coefficient: -0.004490455758681175
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.0012605969152841598
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.04893966151456752
          powers: {elevator: 1}
        - coefficient: -0.4342613732299078
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.006445178934099625
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.0029209701197517755
          powers: {elevator: 2}
        - coefficient: -0.08645515542256182
          powers: {elevator: 1}
        - coefficient: -0.01909636608305472
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.0007929142117123142
          powers: {alpha: 1, elevator: 1}
        - coefficient: 7.617222432258578e-05
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.005470198228231597
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.07241070525876671
          powers: {elevator: 1}
        - coefficient: -0.08665782698501569
          powers: {elevator: 2}
        - coefficient: 0.8193763362551417
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.09895742563790355
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.1305006347173039
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.010412305313721426
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.20493451525358627
          powers: {elevator: 2}
        - coefficient: 0.05828761295326223
          powers: {elevator: 1}
        - coefficient: 0.09912523112535983
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.011653970380874944
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.3214826018352095
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.07763669473042137
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.005416509279654599
          powers: {elevator: 2}
        - coefficient: 0.09125126108431873
          powers: {elevator: 1}
        - coefficient: 0.04799114577256237
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.004911408727828959
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.001956065830082958
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.023886692044097626
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.004936481727475064
          powers: {elevator: 2}
        - coefficient: -0.08667809027815215
          powers: {elevator: 1}
        - coefficient: 0.0037184185579284463
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0038250879043248464
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.0020738354889571803
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.0035689540744411616
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.058261758217873154
          powers: {elevator: 1}
        - coefficient: -0.17639863630362293
          powers: {elevator: 2}
        - coefficient: -0.18365559938523654
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.27792899255594694
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.027274662964413585
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.04793900703082925
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.20521132688925983
          powers: {elevator: 2}
        - coefficient: 0.05840080981222086
          powers: {elevator: 1}
        - coefficient: -0.1592039169490223
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.30799612387037667
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.018337107871813297
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.058138313943420415
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.005423040490645807
          powers: {elevator: 2}
        - coefficient: 0.09140887493930785
          powers: {elevator: 1}
        - coefficient: -0.11003774445405787
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.0058342532397739144
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.027850070901759033
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.0012500550265160263
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.004958968950635378
          powers: {elevator: 2}
        - coefficient: 0.012656985336300716
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0866199081430338
          powers: {elevator: 1}
        - coefficient: -0.16682447335233808
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.016889310876813054
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.004912297744579337
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.0579894830710552
          powers: {elevator: 1}
        - coefficient: -0.1777412220005041
          powers: {elevator: 2}
        - coefficient: -0.7115618780162805
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.053329747589715634
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.060874726342425474
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2762755234408563
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.23487681642297897
          powers: {elevator: 2}
        - coefficient: 0.04783432689076355
          powers: {elevator: 1}
        - coefficient: -0.028240553290021612
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.0408228072594336
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.18174057864889
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.11537425902644839
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.005763392566218585
          powers: {elevator: 2}
        - coefficient: 0.08553410531526708
          powers: {elevator: 1}
        - coefficient: -0.03417928639125419
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.0018343415900924644
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0871849549299996
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.00260067296300154
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.005852405253551357
          powers: {elevator: 2}
        - coefficient: 0.0029620965844005436
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.07725857786304832
          powers: {elevator: 1}
        - coefficient: -0.2733975887983929
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.0022331158859673805
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.0008622746815851993
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.038522725001576136
          powers: {elevator: 1}
        - coefficient: -0.24127056035936562
          powers: {elevator: 2}
        - coefficient: -0.2721194175502632
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.006316921840471484
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.019370417144528623
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.0017510399901551183
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.1624731490066089
          powers: {elevator: 2}
        - coefficient: 0.10411668165451418
          powers: {elevator: 1}
        - coefficient: -0.396554673387354
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.1658892992497617
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.45617199259592967
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.31935693434952817
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.004675233482976939
          powers: {elevator: 2}
        - coefficient: 0.13038447032255734
          powers: {elevator: 1}
        - coefficient: -0.324164184186349
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.01007546962385487
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.009559720293387725
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.11584944931545739
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.008988654617699642
          powers: {elevator: 2}
        - coefficient: -0.01647921067077516
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.06839018064094292
          powers: {elevator: 1}
        - coefficient: -0.32231193555532084
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.011170086825745275
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.006525554103795552
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.004504585881885614
          powers: {elevator: 1}
        - coefficient: -0.4007149254028068
          powers: {elevator: 2}
        - coefficient: -0.4722226891478257
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.9598696104194157
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.026598711314748072
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.28206760729008623
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.25297154374954134
          powers: {elevator: 2}
        - coefficient: 0.15341893474830065
          powers: {elevator: 1}
        - coefficient: -0.5305768638683152
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.04810526625333634
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.02619616884653602
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.21697567593672862
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.006277164569508421
          powers: {elevator: 2}
        - coefficient: 0.19458973305174854
          powers: {elevator: 1}
        - coefficient: -0.5381189847499219
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.0017774721786281396
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0009654609370261335
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.007947268032906189
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.004908141160067996
          powers: {elevator: 2}
        - coefficient: -0.024446024638831068
          powers: {elevator: 1}
        - coefficient: -0.4949583396868086
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.003790400509730744
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.006904967904142465
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.017574441275847837
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.018234739605359852
          powers: {elevator: 1}
        - coefficient: -0.4050478026599203
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.019198080212052753
          powers: {elevator: 2}
        - coefficient: -0.681657369055982
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.4403744636835781
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.032096738888396724
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.1843982730808124
          powers: {elevator: 2}
        - coefficient: 0.12084713804201093
          powers: {elevator: 1}
        - coefficient: -0.4422631119204909
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.03479660219219102
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2719578024499896
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.07784898834860807
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.002378400829827812
          powers: {elevator: 2}
        - coefficient: 0.1493902404212677
          powers: {elevator: 1}
        - coefficient: -0.3928924043485286
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.05491297783351631
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.022635097762416425
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.028756475790797476
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.0026290005417562556
          powers: {elevator: 2}
        - coefficient: -0.11817328328681445
          powers: {elevator: 1}
        - coefficient: -0.22720183828639426
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.02690176445380786
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.009180523803440954
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.0528176871987051
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.045257012485483035
          powers: {elevator: 1}
        - coefficient: -0.5104387132031101
          powers: {elevator: 2}
        - coefficient: -0.3383443280099926
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.9795752859212572
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.2992313143767739
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.0006928653354942037
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.5122640461501304
          powers: {elevator: 2}
        - coefficient: 0.41246721687321297
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0760411310465288
          powers: {elevator: 1}
        - coefficient: -0.04451190353241014
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.08919983657541736
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.23274563501167153
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.008202836782857567
          powers: {elevator: 1}
        - coefficient: 0.039550765521297694
          powers: {elevator: 2}
        - coefficient: -0.050577612915183916
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.010755056619643476
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.13157091202972349
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.13092288595375753
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.006083376762205056
          powers: {elevator: 1}
        - coefficient: 0.009527048663037408
          powers: {elevator: 2}
        - coefficient: -0.5273901108352935
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.04439575947967268
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.007569137465849336
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.009742908774043484
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.10408186391305314
          powers: {elevator: 1}
        - coefficient: -0.6747599880425216
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.6291221001122977
          powers: {elevator: 2}
        - coefficient: 1.0002915530286247
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.014432689961057371
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.2825571843549806
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.1029158717972542
          powers: {elevator: 1}
        - coefficient: -0.24505194447532622
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.37971197012324714
          powers: {elevator: 2}
        - coefficient: -0.1820364094772338
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.6060420585430452
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.6256199428770897
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.22044011823161985
          powers: {elevator: 1}
        - coefficient: 0.007302254147542716
          powers: {elevator: 2}
        - coefficient: -0.5409468587299885
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.001784753790876545
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.00043975294008293935
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.09267843898466285
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.3645636846172173
          powers: {elevator: 1}
        - coefficient: -0.0063338028784237135
          powers: {elevator: 2}
        - coefficient: 0.24056364168230465
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.03370388768064271
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.03082639183193846
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.07113719627065232
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.274338095032599
          powers: {elevator: 1}
        - coefficient: -0.151307597191831
          powers: {elevator: 2}
        - coefficient: -0.10267138312444067
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.27498887407539774
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.6971486081650221
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.8883684246332587
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.18120219972421112
          powers: {elevator: 1}
        - coefficient: -0.0027803793424667025
          powers: {elevator: 2}
        - coefficient: -0.4786119777413471
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.008701360674384793
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.4462843656847984
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.0906573154682866
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.144697113684262
          powers: {elevator: 1}
        - coefficient: -0.1053439881702547
          powers: {elevator: 2}
        - coefficient: 0.34458435752834343
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.29471913754556944
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.10854155310339197
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.26650527214480646
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.22672890859313932
          powers: {elevator: 1}
        - coefficient: 0.04421114941426453
          powers: {elevator: 2}
        - coefficient: -0.12744352451299854
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.05377051541448732
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.04211185551615356
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.09759098546135223
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.29874605134009913
          powers: {elevator: 1}
        - coefficient: 0.13527835715674147
          powers: {elevator: 2}
        - coefficient: 0.1916508446695634
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.5771318154721733
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.4355004314337301
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.14325426211760156
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.14958616709072511
          powers: {elevator: 1}
        - coefficient: 0.06567795398619303
          powers: {elevator: 2}
        - coefficient: -0.5670191834648729
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.18387844185260385
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.8035946558817165
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.4644442934068412
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.12692167071904134
          powers: {elevator: 1}
        - coefficient: 0.25703498994982305
          powers: {elevator: 2}
        - coefficient: -0.6663633835076387
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.40471114225376237
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.0862399750956372
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.44136694000654825
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.36240672679015207
          powers: {elevator: 1}
        - coefficient: -0.24230473378910505
          powers: {elevator: 2}
        - coefficient: 0.6611506665069427
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.1272266894386595
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.06141205416955267
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.4468727153214608
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.3563626622287025
          powers: {elevator: 1}
        - coefficient: -0.2053075840117334
          powers: {elevator: 2}
        - coefficient: 0.21403505718475654
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.16623456000558487
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.01173349163308863
          powers: {alpha: 2, elevator: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        elevator: [-0.4363323129985824, 0.4363323129985824]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        elevator: [-0.4363323129985824, 0.4363323129985824]
      blend_input_2: elevator
      centers_2: [-0.3141592653589793, -0.10471975511965978, 0.10471975511965978, 0.3141592653589793]
      width_2: 0.03141592653589793
      scale: 1.0
    - kind: blended
      name: CX_q_hat
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: 0.050005937449074216
          powers: {q_hat: 1}
        - coefficient: 1.8183411760612345
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: 0.3171362957712377
          powers: {q_hat: 1}
        - coefficient: 5.141792149247459
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 3.4911781957871466
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 0.3129836616454151
          powers: {q_hat: 1}
        - coefficient: 11.724674685283007
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: 0.59129722326397
          powers: {q_hat: 1}
        - coefficient: 8.543625185091626
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: 0.29607331586108665
          powers: {q_hat: 1}
        - coefficient: 10.769238905751168
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -3.1721730108680184
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 2.9437542565826678
          powers: {q_hat: 1}
        - coefficient: 0.9513624240112163
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -4.293931782746131
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 5.378105471585094
          powers: {q_hat: 1}
        - coefficient: -7.086595018871599
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -1.2351316889468276
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 5.272996606030727
          powers: {q_hat: 1}
        - coefficient: -8.309955336495104
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2.1313595660442632
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 2.522658700552302
          powers: {q_hat: 1}
        - coefficient: -3.4918422368829547
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2.9638285199801175
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -1.6336650921368996
          powers: {q_hat: 1}
        - coefficient: 6.318627034039659
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -1.9662792014161625
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 5.057108962650018
          powers: {q_hat: 1}
        - coefficient: -2.559927125834195
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -2.978551840400282
          powers: {alpha: 2, q_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        q_hat: [-0.05, 0.05]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
    CY:
    - kind: polynomial
      name: CY_static
      terms:
      - coefficient: -1.1459155902616458
        powers: {beta: 1}
      validity:
        beta: [-0.5235987755982988, 0.5235987755982988]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: CY_aileron
      terms:
      - coefficient: 0.06016056848873653
        powers: {aileron: 1}
      validity:
        aileron: [-0.3752457891787809, 0.3752457891787809]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: CY_rudder
      terms:
      - coefficient: 0.1642479012708357
        powers: {rudder: 1}
      validity:
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: CY_p_hat
      terms:
      - coefficient: 1.138967912709863
        powers: {alpha: 1, p_hat: 1}
      - coefficient: -4.621055492643974
        powers: {alpha: 6, p_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        p_hat: [-0.1, 0.1]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: CY_r_hat
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: 0.8681717807935303
          powers: {r_hat: 1}
      - - coefficient: 0.8602190302245573
          powers: {r_hat: 1}
      - - coefficient: 0.9177589666209948
          powers: {r_hat: 1}
      - - coefficient: 0.962263335826308
          powers: {r_hat: 1}
      - - coefficient: 0.9674306738955516
          powers: {r_hat: 1}
      - - coefficient: 1.4458774933693443
          powers: {r_hat: 1}
        - coefficient: -1.8001746081681929
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 2.1360583543885547
          powers: {r_hat: 1}
        - coefficient: -3.7806425386475953
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.856665701841902
          powers: {r_hat: 1}
        - coefficient: -2.5790050658414865
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 3.9857062912485914
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -4.888320394897202
          powers: {r_hat: 1}
        - coefficient: 13.639556214757569
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -6.059568410547404
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 11.17837406889616
          powers: {r_hat: 1}
        - coefficient: -13.966469138344456
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -3.9208366142427695
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 6.277646347547784
          powers: {r_hat: 1}
        - coefficient: -12.554360523810152
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 4.123665773940175
          powers: {alpha: 2, r_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        r_hat: [-0.1, 0.1]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
    CZ:
    - kind: blended
      name: CZ_static
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.27647734160950194
          powers: {}
        - coefficient: -5.911381886297576
          powers: {alpha: 1}
        - coefficient: 0.27614036539366504
          powers: {beta: 2}
        - coefficient: 0.4867713837653974
          powers: {alpha: 2}
        - coefficient: 5.906078674684759
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.502782116256733
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.002798119592036308
          powers: {beta: 4}
        - coefficient: 0.04185114127293753
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.15181194658304195
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.006666054881578801
          powers: {beta: 6}
        - coefficient: -0.0997034068129199
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.36166685273103627
          powers: {alpha: 2, beta: 6}
      - - coefficient: -0.09943425202382702
          powers: {}
        - coefficient: -3.8688216800839763
          powers: {alpha: 1}
        - coefficient: 0.6701114241674357
          powers: {alpha: 2}
        - coefficient: 0.09942467834429468
          powers: {beta: 2}
        - coefficient: 3.8687466363287855
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.662340647847716
          powers: {alpha: 2, beta: 2}
        - coefficient: -5.496611799988302e-05
          powers: {beta: 4}
        - coefficient: -0.004984608579668402
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.00013094509443932692
          powers: {beta: 6}
        - coefficient: 0.011874840641603731
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.07543119258318859
          powers: {alpha: 2, beta: 4}
        - coefficient: 0.17970044336500665
          powers: {alpha: 2, beta: 6}
      - - coefficient: -0.09989388357375267
          powers: {}
        - coefficient: -3.6227252356769624
          powers: {alpha: 1}
        - coefficient: 0.09988026636840526
          powers: {beta: 2}
        - coefficient: 3.622157252932127
          powers: {alpha: 1, beta: 2}
      - - coefficient: -0.1008489395847594
          powers: {}
        - coefficient: -3.610869722218419
          powers: {alpha: 1}
        - coefficient: 0.10085696466364809
          powers: {beta: 2}
        - coefficient: 3.610145064727171
          powers: {alpha: 1, beta: 2}
      - - coefficient: -0.08741505396603648
          powers: {}
        - coefficient: -3.68794323400208
          powers: {alpha: 1}
        - coefficient: 0.0876348114430261
          powers: {beta: 2}
        - coefficient: 3.686266443764665
          powers: {alpha: 1, beta: 2}
      - - coefficient: -0.10368640451014141
          powers: {}
        - coefficient: -3.6569683456233695
          powers: {alpha: 1}
        - coefficient: 0.11511883492728668
          powers: {beta: 2}
        - coefficient: 3.582115443258624
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.11983283704941589
          powers: {alpha: 2}
      - - coefficient: -0.22921398002142174
          powers: {}
        - coefficient: -3.290714772754682
          powers: {alpha: 1}
        - coefficient: 0.24500645052980682
          powers: {beta: 2}
        - coefficient: 3.210209791197622
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.10059568271125958
          powers: {alpha: 2}
      - - coefficient: -0.24827616877600162
          powers: {}
        - coefficient: -3.2901904425967228
          powers: {alpha: 1}
        - coefficient: 0.294802493132425
          powers: {beta: 2}
        - coefficient: 3.0965288687499273
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.19977097710271458
          powers: {alpha: 2}
      - - coefficient: -0.5810474171018154
          powers: {}
        - coefficient: 0.6957952617728667
          powers: {beta: 2}
        - coefficient: -2.741187117135551
          powers: {alpha: 1}
        - coefficient: 0.3653584814781137
          powers: {alpha: 2}
        - coefficient: 2.330833034241178
          powers: {alpha: 1, beta: 2}
      - - coefficient: -0.9325182574816093
          powers: {}
        - coefficient: 0.3808804293027572
          powers: {beta: 2}
        - coefficient: -2.3651246023129335
          powers: {alpha: 1}
        - coefficient: 0.6924554652756983
          powers: {alpha: 2}
        - coefficient: 4.024604793261298
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.9386645991545182
          powers: {alpha: 2, beta: 2}
        - coefficient: -10.711846150812558
          powers: {beta: 6}
        - coefficient: 4.4284188311610695
          powers: {beta: 4}
        - coefficient: -13.411717997896861
          powers: {alpha: 1, beta: 4}
        - coefficient: 10.1360384069932
          powers: {alpha: 2, beta: 4}
        - coefficient: 32.57572550424284
          powers: {alpha: 1, beta: 6}
        - coefficient: -24.727437726726233
          powers: {alpha: 2, beta: 6}
      - - coefficient: -2.1203604791499937
          powers: {}
        - coefficient: 0.5174676630542072
          powers: {beta: 2}
        - coefficient: -0.5174325935246821
          powers: {alpha: 1}
        - coefficient: 0.4829605139420013
          powers: {alpha: 2}
        - coefficient: 4.823461861907995
          powers: {alpha: 1, beta: 2}
        - coefficient: -3.3720830273679576
          powers: {alpha: 2, beta: 2}
        - coefficient: 9.707257289556708
          powers: {beta: 4}
        - coefficient: -26.103654216681594
          powers: {alpha: 1, beta: 4}
        - coefficient: 17.52741598885572
          powers: {alpha: 2, beta: 4}
        - coefficient: -15.09289612635395
          powers: {beta: 6}
        - coefficient: 40.64561781909559
          powers: {alpha: 1, beta: 6}
        - coefficient: -27.32979830055505
          powers: {alpha: 2, beta: 6}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: CZ_elevator
      terms:
      - coefficient: -0.4354479242994246
        powers: {elevator: 1}
      validity:
        elevator: [-0.4363323129985824, 0.4363323129985824]
      saturation: {}
      scale: 1.0
    - kind: blended
      name: CZ_q_hat
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -41.931762958190944
          powers: {q_hat: 1}
        - coefficient: -183.45035052610066
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 36.766675959586046
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -28.878241458902856
          powers: {q_hat: 1}
        - coefficient: -33.383158221503024
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 43.34070685925631
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -28.899010809072593
          powers: {q_hat: 1}
        - coefficient: -28.61991346662114
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -31.309302424163967
          powers: {q_hat: 1}
      - - coefficient: -30.939030520124106
          powers: {q_hat: 1}
      - - coefficient: -39.31578330978083
          powers: {q_hat: 1}
        - coefficient: 33.219326037912545
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -27.932351363763043
          powers: {q_hat: 1}
      - - coefficient: -28.596946603398948
          powers: {q_hat: 1}
      - - coefficient: -78.3743473903624
          powers: {q_hat: 1}
        - coefficient: 181.40003278081727
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -167.4739253339812
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 52.42113955902328
          powers: {q_hat: 1}
        - coefficient: -168.4543908532128
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 55.50076399799101
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -47.110554003600235
          powers: {q_hat: 1}
        - coefficient: -5.288141984603383
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 25.886306767268728
          powers: {alpha: 2, q_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        q_hat: [-0.05, 0.05]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
    Cl:
    - kind: blended
      name: Cl_static
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.08333380116468626
          powers: {beta: 1}
        - coefficient: -0.40789391893283444
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.11987729679657085
          powers: {beta: 3}
      - - coefficient: -0.10016142825536568
          powers: {beta: 1}
        - coefficient: -0.5293813121133835
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.3695415825701655
          powers: {beta: 3}
        - coefficient: -0.6062546094859927
          powers: {beta: 5}
        - coefficient: 1.0223096608584212
          powers: {alpha: 1, beta: 3}
      - - coefficient: -0.10231677913186314
          powers: {beta: 1}
        - coefficient: -0.482404922721983
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.41785571881839245
          powers: {beta: 3}
        - coefficient: -0.7790027994106391
          powers: {beta: 5}
        - coefficient: 0.7925517805086456
          powers: {alpha: 1, beta: 3}
      - - coefficient: -0.10262197624779773
          powers: {beta: 1}
        - coefficient: 0.44402399293890005
          powers: {beta: 3}
        - coefficient: -0.48942584601512135
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.8038201222295283
          powers: {beta: 5}
        - coefficient: 0.5660021728419964
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.09689835839698267
          powers: {alpha: 2, beta: 1}
      - - coefficient: -0.10665436476737417
          powers: {beta: 1}
        - coefficient: 0.3297945936901303
          powers: {beta: 3}
        - coefficient: -0.4711860540196419
          powers: {alpha: 1, beta: 1}
        - coefficient: -7.760891924489616
          powers: {beta: 5}
        - coefficient: -0.32472848804495563
          powers: {alpha: 1, beta: 3}
        - coefficient: 63.9787202319498
          powers: {alpha: 1, beta: 5}
        - coefficient: -167.70229033560113
          powers: {alpha: 2, beta: 5}
        - coefficient: 25.754487258261463
          powers: {beta: 7}
        - coefficient: 0.12830717037442183
          powers: {alpha: 2, beta: 1}
        - coefficient: 11.003885185037204
          powers: {alpha: 2, beta: 3}
        - coefficient: -218.44476199662216
          powers: {alpha: 1, beta: 7}
        - coefficient: 490.8149610733404
          powers: {alpha: 2, beta: 7}
        - coefficient: -2.5100894555855216e-09
          powers: {beta: 4}
        - coefficient: 6.990196282465069e-09
          powers: {beta: 6}
        - coefficient: 1.9550372021755238e-10
          powers: {beta: 2}
        - coefficient: -1.998933475812959e-09
          powers: {alpha: 1, beta: 2}
        - coefficient: 5.057817899127138e-09
          powers: {alpha: 2, beta: 2}
        - coefficient: -7.142395823771596e-08
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.8061348720307165e-07
          powers: {alpha: 2, beta: 6}
        - coefficient: 2.5655055837421222e-08
          powers: {alpha: 1, beta: 4}
        - coefficient: -6.489261187935599e-08
          powers: {alpha: 2, beta: 4}
      - - coefficient: -0.13510500733440972
          powers: {beta: 1}
        - coefficient: 0.14060609257567028
          powers: {beta: 3}
        - coefficient: -0.39009739357505513
          powers: {alpha: 1, beta: 1}
        - coefficient: 10.00551998742936
          powers: {beta: 5}
        - coefficient: 5.766244230675407
          powers: {alpha: 1, beta: 3}
        - coefficient: -30.36478992436197
          powers: {beta: 7}
        - coefficient: -69.90958186247339
          powers: {alpha: 1, beta: 5}
        - coefficient: 89.03369395661768
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.2324539535810665
          powers: {alpha: 2, beta: 1}
        - coefficient: -9.828722364419667
          powers: {alpha: 2, beta: 3}
        - coefficient: 178.4861464516158
          powers: {alpha: 1, beta: 7}
        - coefficient: -219.63258229622582
          powers: {alpha: 2, beta: 7}
        - coefficient: -7.987048686888353e-08
          powers: {beta: 6}
        - coefficient: 5.216239762201695e-07
          powers: {alpha: 1, beta: 6}
        - coefficient: -8.471811600865361e-07
          powers: {alpha: 2, beta: 6}
        - coefficient: 2.8770513149959127e-08
          powers: {beta: 4}
        - coefficient: -1.879016054525567e-07
          powers: {alpha: 1, beta: 4}
        - coefficient: 3.051831769415856e-07
          powers: {alpha: 2, beta: 4}
        - coefficient: -2.2496044858118747e-09
          powers: {beta: 2}
        - coefficient: 1.46928920356762e-08
          powers: {alpha: 1, beta: 2}
        - coefficient: -2.3864657296773695e-08
          powers: {alpha: 2, beta: 2}
      - - coefficient: -0.337270035070263
          powers: {beta: 1}
        - coefficient: 5.2201455529697585
          powers: {beta: 3}
        - coefficient: 0.36504729014467485
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.28045304404387383
          powers: {alpha: 2, beta: 1}
        - coefficient: 67.42403966858214
          powers: {beta: 7}
        - coefficient: -322.88908391237595
          powers: {alpha: 1, beta: 7}
        - coefficient: -33.803869456939246
          powers: {beta: 5}
        - coefficient: 153.90782615530716
          powers: {alpha: 1, beta: 5}
        - coefficient: -196.1755534084785
          powers: {alpha: 2, beta: 5}
        - coefficient: -20.5013716271111
          powers: {alpha: 1, beta: 3}
        - coefficient: 24.15566833093942
          powers: {alpha: 2, beta: 3}
        - coefficient: 422.2772270608922
          powers: {alpha: 2, beta: 7}
      - - coefficient: -0.467285694060183
          powers: {beta: 1}
        - coefficient: 0.24692955007285572
          powers: {alpha: 1, beta: 1}
        - coefficient: -6.492867303834605
          powers: {beta: 3}
        - coefficient: 21.949043579647412
          powers: {alpha: 1, beta: 3}
        - coefficient: -115.73159473145928
          powers: {beta: 7}
        - coefficient: 61.29701290977552
          powers: {beta: 5}
        - coefficient: 0.6828529287431969
          powers: {alpha: 2, beta: 1}
        - coefficient: -11.932703346598917
          powers: {alpha: 2, beta: 3}
        - coefficient: -175.14366887585643
          powers: {alpha: 1, beta: 5}
        - coefficient: 60.79956527468002
          powers: {alpha: 2, beta: 5}
        - coefficient: 318.15661527795356
          powers: {alpha: 1, beta: 7}
        - coefficient: -89.76277464122914
          powers: {alpha: 2, beta: 7}
        - coefficient: -1.0711319132171777e-07
          powers: {beta: 6}
        - coefficient: 5.3452022310295485e-11
          powers: {beta: 2}
        - coefficient: 2.439420715575566e-08
          powers: {beta: 4}
        - coefficient: -1.0471351633797754e-07
          powers: {alpha: 1, beta: 4}
        - coefficient: 4.5760920814800367e-07
          powers: {alpha: 1, beta: 6}
        - coefficient: -1.1529710968085457e-10
          powers: {alpha: 1, beta: 2}
        - coefficient: -4.879842890591802e-07
          powers: {alpha: 2, beta: 6}
        - coefficient: 1.1220439273513417e-07
          powers: {alpha: 2, beta: 4}
      - - coefficient: -0.7868019238175951
          powers: {beta: 1}
        - coefficient: 17.213438973713735
          powers: {beta: 5}
        - coefficient: 1.2189401599546419
          powers: {alpha: 1, beta: 1}
        - coefficient: 3.164785237604792
          powers: {beta: 3}
        - coefficient: 6.311013791053442
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.00915355140511649
          powers: {alpha: 2, beta: 1}
        - coefficient: -85.88625006511569
          powers: {beta: 7}
        - coefficient: 391.9175544239161
          powers: {alpha: 1, beta: 7}
        - coefficient: -341.71648378377364
          powers: {alpha: 2, beta: 7}
        - coefficient: -140.50044415543724
          powers: {alpha: 1, beta: 5}
        - coefficient: 156.30927297083602
          powers: {alpha: 2, beta: 5}
        - coefficient: -17.368733208707575
          powers: {alpha: 2, beta: 3}
        - coefficient: 5.98453744103344e-07
          powers: {beta: 6}
        - coefficient: -1.838325417172438e-07
          powers: {beta: 4}
        - coefficient: 1.0238526142869344e-08
          powers: {beta: 2}
        - coefficient: 6.577407855890967e-07
          powers: {alpha: 1, beta: 4}
        - coefficient: -3.689706786155634e-08
          powers: {alpha: 1, beta: 2}
        - coefficient: 3.320723469981269e-08
          powers: {alpha: 2, beta: 2}
        - coefficient: -2.1356875304345953e-06
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.9035172121385028e-06
          powers: {alpha: 2, beta: 6}
        - coefficient: -5.877617194922752e-07
          powers: {alpha: 2, beta: 4}
      - - coefficient: 2.813697580135178
          powers: {beta: 3}
        - coefficient: -0.18888396697253929
          powers: {beta: 1}
        - coefficient: 1.1187361412993857
          powers: {alpha: 1, beta: 1}
        - coefficient: -1.452961630846135
          powers: {alpha: 2, beta: 1}
        - coefficient: -17.271965485202422
          powers: {alpha: 1, beta: 3}
        - coefficient: 22.297164732967246
          powers: {alpha: 2, beta: 3}
        - coefficient: -5.1960578631241745
          powers: {beta: 5}
        - coefficient: 39.308449764578484
          powers: {alpha: 1, beta: 5}
        - coefficient: -78.5554777297045
          powers: {alpha: 2, beta: 5}
        - coefficient: -23.372119244883653
          powers: {beta: 7}
        - coefficient: 55.76562565558905
          powers: {alpha: 1, beta: 7}
        - coefficient: 41.716763128269235
          powers: {alpha: 2, beta: 7}
        - coefficient: -7.535668527836009e-07
          powers: {beta: 6}
        - coefficient: -2.2058027343870796e-08
          powers: {beta: 2}
        - coefficient: 2.746576689616148e-07
          powers: {beta: 4}
        - coefficient: 2.2015705079215287e-06
          powers: {alpha: 1, beta: 6}
        - coefficient: -1.6005544261784468e-06
          powers: {alpha: 2, beta: 6}
        - coefficient: -8.043136920260516e-07
          powers: {alpha: 1, beta: 4}
        - coefficient: 5.862663572256827e-07
          powers: {alpha: 2, beta: 4}
        - coefficient: 6.487622910068689e-08
          powers: {alpha: 1, beta: 2}
        - coefficient: -4.7515239835357974e-08
          powers: {alpha: 2, beta: 2}
      - - coefficient: 1.3516698996199712
          powers: {beta: 1}
        - coefficient: -37.25811528792887
          powers: {beta: 3}
        - coefficient: -3.4672816818265564
          powers: {alpha: 1, beta: 1}
        - coefficient: 104.0434194431686
          powers: {alpha: 1, beta: 3}
        - coefficient: -552.4359157520822
          powers: {beta: 7}
        - coefficient: 1688.0579787071372
          powers: {alpha: 1, beta: 7}
        - coefficient: 263.89808744373096
          powers: {beta: 5}
        - coefficient: -785.8118234915081
          powers: {alpha: 1, beta: 5}
        - coefficient: 553.9097731155435
          powers: {alpha: 2, beta: 5}
        - coefficient: -1216.3659261311254
          powers: {alpha: 2, beta: 7}
        - coefficient: -69.62996583767006
          powers: {alpha: 2, beta: 3}
        - coefficient: 1.9678625971795267
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.3061507185682536e-07
          powers: {beta: 2}
        - coefficient: 3.5045508007132724e-07
          powers: {alpha: 1, beta: 2}
        - coefficient: -5.0277744825570715e-06
          powers: {beta: 6}
        - coefficient: 1.3488255096250119e-05
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.7631528091997417e-06
          powers: {beta: 4}
        - coefficient: -4.7303058998399794e-06
          powers: {alpha: 1, beta: 4}
        - coefficient: -2.3481248064710204e-07
          powers: {alpha: 2, beta: 2}
        - coefficient: 3.1691287787330666e-06
          powers: {alpha: 2, beta: 4}
        - coefficient: -9.036243528334528e-06
          powers: {alpha: 2, beta: 6}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: blended
      name: Cl_aileron
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.17483316683419134
          powers: {aileron: 1}
        - coefficient: -0.32487074880827155
          powers: {aileron: 1, alpha: 1}
        - coefficient: -0.029238430763934214
          powers: {aileron: 1, alpha: 2}
      - - coefficient: -0.14425248806212018
          powers: {aileron: 1}
        - coefficient: 0.019544389144654034
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.03858390549430158
          powers: {aileron: 1, alpha: 1}
        - coefficient: 0.15693574924286516
          powers: {aileron: 1, alpha: 2}
      - - coefficient: -0.14500856847862054
          powers: {aileron: 1}
        - coefficient: 0.023077691972085323
          powers: {aileron: 1, beta: 1}
      - - coefficient: -0.15725133340315584
          powers: {aileron: 1}
        - coefficient: 0.02839658006593981
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.1341089463696727
          powers: {aileron: 1, alpha: 1}
      - - coefficient: -0.13502795465247056
          powers: {aileron: 1}
        - coefficient: 0.048580559764416005
          powers: {aileron: 1, beta: 1}
        - coefficient: -0.5846352208442412
          powers: {aileron: 1, beta: 3}
        - coefficient: 3.590383491672936
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -5.245264236908364
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 0.006115124180496542
          powers: {aileron: 1, alpha: 1}
      - - coefficient: -0.20223852047321197
          powers: {aileron: 1}
        - coefficient: -1.5997718097363933
          powers: {aileron: 1, beta: 3}
        - coefficient: 5.381577008084297
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 0.33748473529193257
          powers: {aileron: 1, alpha: 1}
        - coefficient: -0.02287417485172133
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.3090931208349824
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -0.1489162854908554
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -0.30372111322050155
          powers: {aileron: 1, alpha: 2}
        - coefficient: 2.991923358724787
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 0.5436670858780386
          powers: {aileron: 1, beta: 2}
        - coefficient: -3.3077414288980305
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: 5.005930859011901
          powers: {aileron: 1, alpha: 2, beta: 2}
      - - coefficient: -0.17108744203933418
          powers: {aileron: 1}
        - coefficient: 1.321741479507282
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.10368977148195062
          powers: {aileron: 1, alpha: 1}
        - coefficient: 0.33610960919341765
          powers: {aileron: 1, beta: 1}
        - coefficient: -0.766967300824071
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -2.208691757069512
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 0.746646686002301
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 0.11573940438860399
          powers: {aileron: 1, alpha: 2}
        - coefficient: -0.39308679526745866
          powers: {aileron: 1, beta: 2}
        - coefficient: 1.7953765361912744
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -2.013105224307137
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: -0.012558700667321624
          powers: {aileron: 1, alpha: 2, beta: 1}
      - - coefficient: -0.22459271929226068
          powers: {aileron: 1}
        - coefficient: 1.5241077386232014
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.2928313154396648
          powers: {aileron: 1, alpha: 1}
        - coefficient: -1.550843774038748
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -0.23041014674678492
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.5041660614008254
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 0.05057509130415955
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -0.01327758765026766
          powers: {aileron: 1, beta: 2}
        - coefficient: -0.2277450242629913
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -1.8623948978097853
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 0.6491607189150084
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: -0.03768170895038622
          powers: {aileron: 1, alpha: 2}
      - - coefficient: -0.17746762963346846
          powers: {aileron: 1}
        - coefficient: -0.7861963286873569
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.17511676935562553
          powers: {aileron: 1, alpha: 1}
        - coefficient: 0.06050667921338381
          powers: {aileron: 1, beta: 2}
        - coefficient: 0.38652992799255526
          powers: {aileron: 1, beta: 1}
        - coefficient: -0.5603672781665067
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -0.0005798421545866617
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -0.05684314500080551
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: 0.015573438084859309
          powers: {aileron: 1, alpha: 2}
        - coefficient: 0.982858118464234
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 1.7486277828448906
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: -0.16764997163894477
          powers: {aileron: 1, alpha: 2, beta: 1}
      - - coefficient: -0.1765836934060195
          powers: {aileron: 1}
        - coefficient: 1.657115946070865
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.18295668595308165
          powers: {aileron: 1, alpha: 1}
        - coefficient: -0.2188227105021633
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 0.24924607062864154
          powers: {aileron: 1, beta: 2}
        - coefficient: -0.26078765632722334
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -0.10864377550138596
          powers: {aileron: 1, beta: 1}
        - coefficient: -0.17273798837874135
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -2.848706868192358
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 0.5272745990847169
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: 0.00030316540875035115
          powers: {aileron: 1, alpha: 2}
        - coefficient: -0.1377793405256047
          powers: {aileron: 1, alpha: 2, beta: 2}
      - - coefficient: -0.15393786923111882
          powers: {aileron: 1}
        - coefficient: 0.02550823700997967
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.15073739243977172
          powers: {aileron: 1, alpha: 1}
        - coefficient: 1.1770653536034046
          powers: {aileron: 1, beta: 3}
        - coefficient: -1.504160617533346
          powers: {aileron: 1, alpha: 1, beta: 3}
      validity:
        aileron: [-0.3752457891787809, 0.3752457891787809]
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: blended
      name: Cl_rudder
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: 0.02841638196610991
          powers: {rudder: 1}
        - coefficient: -0.6507513410835969
          powers: {beta: 3, rudder: 1}
        - coefficient: -6.931136839739203
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.012246882700384395
          powers: {beta: 1, rudder: 1}
        - coefficient: -15.11348096544896
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: 0.025501355726857987
          powers: {rudder: 1}
        - coefficient: -0.008539365919185901
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.025855182563623378
          powers: {rudder: 1}
        - coefficient: -0.018913104530149362
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.025687131310287187
          powers: {rudder: 1}
        - coefficient: 0.02561268579218236
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.5225496767824891
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.024396191197680345
          powers: {rudder: 1}
        - coefficient: -0.04715805907215622
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.351672804163436
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.3888822350486052
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.02271861281227293
          powers: {rudder: 1}
        - coefficient: 0.24239666886073416
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.2465127461337269
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.0435918078541957
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -1.9253327170446097
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 3.521361154967506
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.15703864307487098
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.9834246280178698
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 1.6146538760561155
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: 0.006394600475944965
          powers: {rudder: 1}
        - coefficient: 0.08061999763680307
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.1305441410017246
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.5754391349006995
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.06275758475508685
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.5123201205975983
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.47300809762345614
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.2659647057428423
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.7420839453803677
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.0833216528103113
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.10920885218938631
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.5160985686220306
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 0.060251491822802705
          powers: {rudder: 1}
        - coefficient: 0.05244785920848885
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.014342491484751089
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.10303607895086693
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.382695190837313
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.00883051371776471
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.2637831806927406
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.09524353321055128
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.22261397176792327
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1.169185322799011
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.350843470602732
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.03602437936552661
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.004982787957980552
          powers: {rudder: 1}
        - coefficient: 0.25144615402823517
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.16174457064267547
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.6930347639808139
          powers: {beta: 3, rudder: 1}
        - coefficient: 3.1658779565648327
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.35381234870508005
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.03078505079567234
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.22489174787888108
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.05745587516597018
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.08982053041858447
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.3605991622872108
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -0.018215511059802424
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.06784854664827454
          powers: {rudder: 1}
        - coefficient: -0.5879165906750782
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.09132914683323032
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.26759101240142796
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.3321169743349535
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.8162908532563823
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.530694894307971
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.1486111428113928
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.23317244026534345
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.013380329253441401
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.011711812891318858
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.05136422479471988
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 0.05604510240992933
          powers: {rudder: 1}
        - coefficient: 1.6112099154284039
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.2229414704064752
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.06152237076586448
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.24604629275079073
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.3445552270595815
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.020764444268692384
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.0674090187895697
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -0.1698070896702079
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.16074830732466694
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.010761888840506132
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.005186991775129752
          powers: {alpha: 2, rudder: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: Cl_p_hat
      terms:
      - coefficient: -0.41032850527684883
        powers: {p_hat: 1}
      - coefficient: 1.30482924536728
        powers: {alpha: 2, p_hat: 1}
      - coefficient: -0.775915707590338
        powers: {alpha: 3, p_hat: 1}
      - coefficient: -0.1423160575255778
        powers: {alpha: 1, p_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        p_hat: [-0.1, 0.1]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: Cl_r_hat
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: 0.07371604417409491
          powers: {r_hat: 1}
        - coefficient: 1.1440604941992865
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.06274160892684474
          powers: {r_hat: 1}
        - coefficient: 1.0166023434898803
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.0625096264368907
          powers: {r_hat: 1}
        - coefficient: 0.5841006375191575
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.019880853319335538
          powers: {r_hat: 1}
        - coefficient: 1.073772254385951
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.15973341203271038
          powers: {r_hat: 1}
        - coefficient: 0.2716364603604107
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.034472047280238845
          powers: {r_hat: 1}
        - coefficient: 1.0121494161147155
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.023541215945976957
          powers: {r_hat: 1}
        - coefficient: 0.6756816862947583
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 0.8834447191812212
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -1.3025325690738025
          powers: {r_hat: 1}
        - coefficient: 5.088016123612809
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -2.5241417902416954
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 4.232584771335546
          powers: {r_hat: 1}
        - coefficient: -7.117982835491562
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 0.6060557126064546
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -2.2682116529992946
          powers: {r_hat: 1}
        - coefficient: 4.038681831742371
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -0.2376654374569331
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 4.525989326278408
          powers: {r_hat: 1}
        - coefficient: -3.2968434913509452
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -3.676176143685856
          powers: {alpha: 2, r_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        r_hat: [-0.1, 0.1]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
    Cm:
    - kind: blended
      name: Cm_static
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: 0.0050901226201530885
          powers: {}
        - coefficient: 0.28605715455293296
          powers: {alpha: 1}
        - coefficient: -0.03841195476017328
          powers: {alpha: 2}
      - - coefficient: -0.009094650721338898
          powers: {}
        - coefficient: 0.12142718526053102
          powers: {alpha: 1}
        - coefficient: -0.06487284109387269
          powers: {alpha: 2}
      - - coefficient: -0.00908082648526051
          powers: {}
        - coefficient: 0.04912559123379341
          powers: {alpha: 1}
        - coefficient: -0.03745909771212082
          powers: {alpha: 2}
      - - coefficient: -0.003626284833958371
          powers: {}
        - coefficient: -0.0197571585464229
          powers: {alpha: 1}
        - coefficient: 0.042061108689980475
          powers: {alpha: 2}
        - coefficient: 4.0855908445305195e-05
          powers: {beta: 2}
        - coefficient: -0.000321649441280193
          powers: {beta: 4}
        - coefficient: 0.0007018353540890331
          powers: {beta: 6}
        - coefficient: -0.012100511099200009
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.0055437435810821575
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.000703817816917553
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.05089953350098554
          powers: {alpha: 2, beta: 6}
        - coefficient: -0.023311074125376936
          powers: {alpha: 2, beta: 4}
        - coefficient: 0.0029580132038291066
          powers: {alpha: 2, beta: 2}
      - - coefficient: -0.03724979160299019
          powers: {}
        - coefficient: 0.18083593480288818
          powers: {alpha: 1}
        - coefficient: -0.004318692369897458
          powers: {alpha: 2}
        - coefficient: -0.010096989712181263
          powers: {beta: 6}
        - coefficient: 0.004588892443152854
          powers: {beta: 4}
        - coefficient: -0.0005757216338902815
          powers: {beta: 2}
        - coefficient: 0.09651667730891679
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.04384854614350647
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.005498118669838562
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.013038729028239718
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.22910944050160134
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.10404677096279752
          powers: {alpha: 2, beta: 4}
      - - coefficient: 0.013556755627558882
          powers: {}
        - coefficient: 0.0073773277616691595
          powers: {alpha: 1}
        - coefficient: -0.0838753398210536
          powers: {alpha: 2}
        - coefficient: 0.002965814532389408
          powers: {beta: 2}
        - coefficient: 0.0544282038204669
          powers: {beta: 6}
        - coefficient: -0.024302048845713676
          powers: {beta: 4}
        - coefficient: -0.36089765073488156
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.5960105229142243
          powers: {alpha: 2, beta: 6}
        - coefficient: -0.019629143899818704
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.03235397523532393
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.161025889234535
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.2657315217923559
          powers: {alpha: 2, beta: 4}
      - - coefficient: 0.04399604240245778
          powers: {}
        - coefficient: -0.1340470300570315
          powers: {alpha: 1}
        - coefficient: 0.07234052981890443
          powers: {alpha: 2}
        - coefficient: -0.004543239733874318
          powers: {beta: 2}
        - coefficient: 0.022852996913859447
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.11157126086656982
          powers: {beta: 6}
        - coefficient: 0.04497327017031183
          powers: {beta: 4}
        - coefficient: 0.5686229475553619
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.722886077277213
          powers: {alpha: 2, beta: 6}
        - coefficient: -0.228251940068323
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.28891108280660005
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.02865342583841472
          powers: {alpha: 2, beta: 2}
      - - coefficient: -0.076488163586896
          powers: {}
        - coefficient: 0.17984378946093207
          powers: {alpha: 1}
        - coefficient: -0.014486391240212558
          powers: {alpha: 2}
        - coefficient: -0.008636630876001262
          powers: {beta: 2}
        - coefficient: 0.004488051197855719
          powers: {beta: 4}
        - coefficient: 0.0837605751259977
          powers: {beta: 6}
        - coefficient: -0.026167226823622408
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.33915691009486176
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.0374844852774881
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.3422500247401935
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.035181692651418656
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.04058555173964001
          powers: {alpha: 2, beta: 2}
      - - coefficient: 0.05764038789212934
          powers: {}
        - coefficient: -0.021471317612068316
          powers: {alpha: 1}
        - coefficient: -0.11957820843397894
          powers: {alpha: 2}
        - coefficient: 0.4387202960910974
          powers: {beta: 6}
        - coefficient: -1.582749611715542
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.33232461544821756
          powers: {beta: 4}
        - coefficient: 1.188097658850389
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.06641234381326737
          powers: {beta: 2}
        - coefficient: -0.23618150098325796
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.20974753678839098
          powers: {alpha: 2, beta: 2}
        - coefficient: 1.4258526062522618
          powers: {alpha: 2, beta: 6}
        - coefficient: -1.0607448396006278
          powers: {alpha: 2, beta: 4}
      - - coefficient: 0.17013904774368022
          powers: {}
        - coefficient: -0.39694861129707354
          powers: {alpha: 1}
        - coefficient: 0.19422533464297984
          powers: {alpha: 2}
        - coefficient: 0.583631335270409
          powers: {beta: 4}
        - coefficient: -1.7448427242438758
          powers: {alpha: 1, beta: 4}
        - coefficient: 1.3012676065375166
          powers: {alpha: 2, beta: 4}
        - coefficient: -1.4776097602841447
          powers: {beta: 6}
        - coefficient: 4.473203243483117
          powers: {alpha: 1, beta: 6}
        - coefficient: -3.3806169346980965
          powers: {alpha: 2, beta: 6}
        - coefficient: -0.05339851116773896
          powers: {beta: 2}
        - coefficient: 0.15454507276674742
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.11117439461780922
          powers: {alpha: 2, beta: 2}
      - - coefficient: -0.2627963442012901
          powers: {}
        - coefficient: 0.22611294368101045
          powers: {alpha: 1}
        - coefficient: 0.19010800751436227
          powers: {alpha: 2}
        - coefficient: -0.42115263094756283
          powers: {beta: 2}
        - coefficient: 1.1300347821364018
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.7571775987243445
          powers: {alpha: 2, beta: 2}
        - coefficient: 1.8522185861462437
          powers: {beta: 4}
        - coefficient: -1.9508237058722433
          powers: {beta: 6}
        - coefficient: -4.974805414972512
          powers: {alpha: 1, beta: 4}
        - coefficient: 3.3365294943699433
          powers: {alpha: 2, beta: 4}
        - coefficient: 5.25190293283308
          powers: {alpha: 1, beta: 6}
        - coefficient: -3.530233069941002
          powers: {alpha: 2, beta: 6}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: blended
      name: Cm_elevator
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.3367892191565622
          powers: {elevator: 1}
        - coefficient: -0.08531729117775155
          powers: {elevator: 2}
        - coefficient: -0.3242752187923254
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.031839829406015936
          powers: {alpha: 2, elevator: 2}
        - coefficient: 1.5576896198044492
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.06449059932365196
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.3227454630837846
          powers: {elevator: 1}
        - coefficient: 0.004157522580042082
          powers: {elevator: 2}
        - coefficient: 0.019902432142691537
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0059905408789986975
          powers: {alpha: 2, elevator: 2}
        - coefficient: 1.6119824930648508
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.06906343165650872
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.5818111590430295
          powers: {elevator: 1}
        - coefficient: 0.15632346113167142
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.011655633594270012
          powers: {elevator: 2}
        - coefficient: -0.0440908117891339
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.027651473006810735
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.003611121228452384
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.7185993752527472
          powers: {elevator: 1}
        - coefficient: 0.8614650581498723
          powers: {elevator: 2}
        - coefficient: 2.6343397923899765
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.03782729463912963
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.26028401487167474
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.0356320245772956
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.6063641752544924
          powers: {elevator: 1}
        - coefficient: -0.34164476394188964
          powers: {elevator: 2}
        - coefficient: -1.5022636899075852
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.2799843255293351
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.2348789104294173
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.2488916176122123
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.5519366502440216
          powers: {elevator: 1}
        - coefficient: 0.005567891941929738
          powers: {elevator: 2}
        - coefficient: -0.9889881220859607
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.24678035222743633
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.03627037409019632
          powers: {alpha: 1, elevator: 2}
        - coefficient: -6.251320594950156e-05
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.5344303179648734
          powers: {elevator: 1}
        - coefficient: -0.007930703328981513
          powers: {elevator: 2}
        - coefficient: 0.01449872050531698
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.7011002243727499
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.030858584404873872
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.003792099793515042
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.6074752458708833
          powers: {elevator: 1}
        - coefficient: 0.4581870264954985
          powers: {elevator: 2}
        - coefficient: 1.0113319522443602
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.9655472146990163
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.15986835254257933
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.0042067947710357195
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.6083260211315377
          powers: {elevator: 1}
        - coefficient: -0.3441091505903239
          powers: {elevator: 2}
        - coefficient: 0.2283189819250569
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.5606341937603039
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.9041043620922554
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.8306755944848224
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.5535491799053767
          powers: {elevator: 1}
        - coefficient: 0.005596271228000304
          powers: {elevator: 2}
        - coefficient: 0.08701307140258635
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.45239582387574373
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.008785920813605626
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.014005757066160354
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.5342402903155287
          powers: {elevator: 1}
        - coefficient: -0.007912753339301649
          powers: {elevator: 2}
        - coefficient: -0.5481749213397237
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.006223841901735594
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.0034103631977056366
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.15672936666786513
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.6070412140006519
          powers: {elevator: 1}
        - coefficient: 0.4566460646111466
          powers: {elevator: 2}
        - coefficient: -0.6675283354161679
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.20345252780158146
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.7558981844731828
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.3027994470514896
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.6023637890826568
          powers: {elevator: 1}
        - coefficient: -0.40677269139892586
          powers: {elevator: 2}
        - coefficient: 1.5476652354609228
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.1008011570287474
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.3883077045251703
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.4853729707671064
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.5364276147393395
          powers: {elevator: 1}
        - coefficient: 0.0069800419376177866
          powers: {elevator: 2}
        - coefficient: -0.0220101897470144
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.025771272321488216
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.16318972306834423
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.3807501125509452
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.5798908590696508
          powers: {elevator: 1}
        - coefficient: -0.008958778771009314
          powers: {elevator: 2}
        - coefficient: 0.006516419298006236
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0061385338484540595
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.007166031666496184
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.17117141721250867
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.6669372878911003
          powers: {elevator: 1}
        - coefficient: 0.5469671468898996
          powers: {elevator: 2}
        - coefficient: 0.03828672537884849
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.15418938545133334
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2910197411507722
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0844683475384645
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.40265123705273675
          powers: {elevator: 1}
        - coefficient: -1.014263744005803
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.05926697481034672
          powers: {elevator: 2}
        - coefficient: 0.19741282020573453
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.1954539235265098
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.9057618747990394
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.420488450845151
          powers: {elevator: 1}
        - coefficient: 0.0051974505120197636
          powers: {elevator: 2}
        - coefficient: -0.025506462257473935
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.05652267428641385
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.7417841017670568
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.14649132285060326
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.6937638128315113
          powers: {elevator: 1}
        - coefficient: 0.00031760072580389585
          powers: {elevator: 2}
        - coefficient: -0.05685010845773391
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.6297158403151443
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.07236816403524053
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.05382803948528556
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.7429740217873703
          powers: {elevator: 1}
        - coefficient: 0.30988461249295773
          powers: {elevator: 2}
        - coefficient: 0.4704387073419777
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.13130400355716734
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.002664450920987
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.3262395885607962
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.9842986595622413
          powers: {elevator: 1}
        - coefficient: -1.002249485264009
          powers: {elevator: 2}
        - coefficient: 1.574239239700745
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.2351338004883505
          powers: {alpha: 2, elevator: 1}
        - coefficient: 3.984172115014005
          powers: {alpha: 1, elevator: 2}
        - coefficient: -3.486387688135777
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.7752887878613138
          powers: {elevator: 1}
        - coefficient: -0.0018350582769863075
          powers: {elevator: 2}
        - coefficient: 0.050390059548224383
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.13519691304871723
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.6082369907362074
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.12724078635668004
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.6387664347188726
          powers: {elevator: 1}
        - coefficient: -0.04410484333906869
          powers: {elevator: 2}
        - coefficient: 0.3447778908406213
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.18945527117981675
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.24494746911699128
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.22563560597591398
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.8344422752281652
          powers: {elevator: 1}
        - coefficient: 1.245847893299139
          powers: {elevator: 2}
        - coefficient: 0.7191060963616468
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.26884313689805556
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.478602771301593
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.04965580773040849
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.58355192040888
          powers: {elevator: 1}
        - coefficient: 0.013084424780221902
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.01898157756357917
          powers: {elevator: 2}
      - - coefficient: -0.571383210657079
          powers: {elevator: 1}
        - coefficient: -0.052252691395099436
          powers: {elevator: 2}
        - coefficient: -0.07644299556169173
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.16774277827059939
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.2829410088064681
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.3835038918744165
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.34045169260878877
          powers: {elevator: 1}
        - coefficient: 0.07743226410665656
          powers: {elevator: 2}
        - coefficient: -0.4133939205834297
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.4949824696074476
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.4000331983317911
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.09530921439860472
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.31333873168558385
          powers: {elevator: 1}
        - coefficient: -0.28536503365440785
          powers: {elevator: 2}
        - coefficient: 1.8792492137673957
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.02732129681368775
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.6067801149968408
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.21714140290121783
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.5864142742804369
          powers: {elevator: 1}
        - coefficient: 0.035007782129146556
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.6168772821066724
          powers: {elevator: 1}
        - coefficient: 0.1124553883160156
          powers: {elevator: 2}
        - coefficient: 0.13666339041287065
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.447800005034469
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.0836298887926028
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.4426624826960614
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.8056627027929085
          powers: {elevator: 1}
        - coefficient: -0.07443280338109226
          powers: {elevator: 2}
        - coefficient: 0.3068849963036773
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.6413848549741281
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.03945182366617341
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.36707792148234136
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.6837672425419316
          powers: {elevator: 1}
        - coefficient: -0.661571471556323
          powers: {elevator: 2}
        - coefficient: 2.748368243586614
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.13722961967181285
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.0240141175915246
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.014556446771404658
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.9962001454910637
          powers: {elevator: 1}
        - coefficient: 0.7923909719635834
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.8267318541999025
          powers: {elevator: 2}
        - coefficient: 1.5807287610814469
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.049422486551741585
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.837248847977321
          powers: {elevator: 1}
        - coefficient: 0.09958728178978767
          powers: {elevator: 2}
        - coefficient: 0.44382572978403845
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.33078341414226337
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.13461874802878937
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.26584788964093103
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.9586096524586011
          powers: {elevator: 1}
        - coefficient: -0.05493539608380621
          powers: {elevator: 2}
        - coefficient: 0.8982405122655751
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.15310808571145423
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.028909276588620123
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.1450345222437318
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.9425606375062502
          powers: {elevator: 1}
        - coefficient: 0.07227746787875611
          powers: {elevator: 2}
        - coefficient: 0.5205559785485855
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.7688169884805087
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.23838125872826424
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.7969304922049815
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -1.09526218063181
          powers: {elevator: 1}
        - coefficient: 1.0626127241740395
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.4214880508430206
          powers: {elevator: 2}
        - coefficient: -0.12725909768450547
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.9950508745855016
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.12413949039676739
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -1.0077680953183137
          powers: {elevator: 1}
        - coefficient: 0.8358829138481616
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.08102489962191839
          powers: {elevator: 2}
        - coefficient: -0.05131026423093086
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2423244943441015
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.1699625077890242
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -1.2888642250500049
          powers: {elevator: 1}
        - coefficient: -0.25860616798205854
          powers: {elevator: 2}
        - coefficient: 1.4013048180946397
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.7181645933259502
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.5284809617594957
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.09162390369121284
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.361497878020804
          powers: {elevator: 1}
        - coefficient: 0.9703767517320853
          powers: {elevator: 2}
        - coefficient: 1.0904593196013823
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.3845385578829448
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.9404093947821287
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.4304872376230243
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.3118046638455818
          powers: {elevator: 1}
        - coefficient: 0.6206267106493667
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.4832589722518268
          powers: {elevator: 2}
        - coefficient: -2.1037387966195507
          powers: {alpha: 1, elevator: 2}
        - coefficient: 2.4712903650925573
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.955465234191299
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.681218653977692
          powers: {elevator: 1}
        - coefficient: -0.014225753426026779
          powers: {elevator: 2}
        - coefficient: 0.03701537765264647
          powers: {alpha: 1, elevator: 2}
        - coefficient: 1.7355290290179015
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.035750987950662144
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.04209710898600966
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.7982328305589911
          powers: {elevator: 1}
        - coefficient: -1.0939994092329692
          powers: {elevator: 2}
        - coefficient: 0.5766707252977462
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.8114693580578525
          powers: {alpha: 1, elevator: 2}
        - coefficient: -1.820280842108911
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.2674860155079177
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.191262038124911
          powers: {elevator: 1}
        - coefficient: 2.8809206279828357
          powers: {elevator: 2}
        - coefficient: 0.6301494827766266
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.742995801523326
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.4654184691258758
          powers: {alpha: 1, elevator: 2}
        - coefficient: -2.218307268418415
          powers: {alpha: 2, elevator: 2}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        elevator: [-0.4363323129985824, 0.4363323129985824]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        elevator: [-0.4363323129985824, 0.4363323129985824]
      blend_input_2: elevator
      centers_2: [-0.3141592653589793, -0.10471975511965978, 0.10471975511965978, 0.3141592653589793]
      width_2: 0.03141592653589793
      scale: 1.0
    - kind: blended
      name: Cm_q_hat
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -3.6927080123969236
          powers: {q_hat: 1}
        - coefficient: 19.397438818682417
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -4.351551700905407
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -5.233330830710212
          powers: {q_hat: 1}
        - coefficient: 1.6755001816285755
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -5.235693855182982
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -5.232879802083615
          powers: {q_hat: 1}
        - coefficient: -0.14191965226738323
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -3.4376393967503986
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -4.42765029071128
          powers: {q_hat: 1}
        - coefficient: -9.614003726672818
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -4.833172775747512
          powers: {q_hat: 1}
        - coefficient: -8.204647152796671
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 5.243901973214525
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -9.361154106661681
          powers: {q_hat: 1}
        - coefficient: 10.380963491944062
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 0.2755581130556665
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -4.893164149194892
          powers: {q_hat: 1}
        - coefficient: -1.4945901490261886
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -2.3741185243855107
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -5.039788145345238
          powers: {q_hat: 1}
        - coefficient: -2.2059548004883425
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -5.308003222112412
          powers: {q_hat: 1}
        - coefficient: -1.7371182644479353
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -6.498221250488287
          powers: {q_hat: 1}
      - - coefficient: -11.649018289489764
          powers: {q_hat: 1}
        - coefficient: 7.203591574798483
          powers: {alpha: 1, q_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        q_hat: [-0.05, 0.05]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
    Cn:
    - kind: blended
      name: Cn_static
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: 0.22628646785790885
          powers: {beta: 1}
        - coefficient: 0.3926796550380119
          powers: {beta: 3}
        - coefficient: 4.33411472984465
          powers: {alpha: 1, beta: 3}
        - coefficient: -1.9892270094355196
          powers: {beta: 5}
        - coefficient: -13.232420360198102
          powers: {alpha: 1, beta: 5}
      - - coefficient: 0.23094583167825747
          powers: {beta: 1}
        - coefficient: -0.10192969642518392
          powers: {beta: 3}
        - coefficient: 1.5624972590526212
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.10718075115060922
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.005986982785704213
          powers: {alpha: 2, beta: 1}
      - - coefficient: 0.230949167314444
          powers: {beta: 1}
        - coefficient: -0.10322159960995103
          powers: {beta: 3}
        - coefficient: -0.06827025348005432
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.7792862511193649
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.022455726765622002
          powers: {alpha: 1, beta: 1}
      - - coefficient: 0.22638611471268816
          powers: {beta: 1}
        - coefficient: -0.8772369294445533
          powers: {beta: 5}
        - coefficient: -10.856241262220006
          powers: {alpha: 1, beta: 5}
        - coefficient: 3.2689322751903855
          powers: {beta: 7}
        - coefficient: 0.05345135735582528
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.06205541147301346
          powers: {alpha: 2, beta: 1}
        - coefficient: 25.401658978146497
          powers: {alpha: 1, beta: 7}
      - - coefficient: 0.24667430950880584
          powers: {beta: 1}
        - coefficient: -0.06551129142573572
          powers: {alpha: 1, beta: 1}
        - coefficient: 1.0200198916202317
          powers: {beta: 3}
        - coefficient: 20.698880694330814
          powers: {beta: 7}
        - coefficient: -0.07663444524866048
          powers: {alpha: 2, beta: 1}
        - coefficient: -9.133745658986026
          powers: {beta: 5}
        - coefficient: 43.482668491017634
          powers: {alpha: 1, beta: 5}
        - coefficient: -67.35877604884328
          powers: {alpha: 2, beta: 5}
        - coefficient: -101.73714203847756
          powers: {alpha: 1, beta: 7}
        - coefficient: -5.999176112549482
          powers: {alpha: 1, beta: 3}
        - coefficient: 228.69076250396176
          powers: {alpha: 2, beta: 7}
        - coefficient: 3.305022771171925
          powers: {alpha: 2, beta: 3}
        - coefficient: 1.7936337472275047e-10
          powers: {beta: 6}
        - coefficient: -8.922130269395399e-10
          powers: {alpha: 1, beta: 6}
        - coefficient: -5.703810416726245e-11
          powers: {beta: 2}
        - coefficient: 5.772080796252588e-10
          powers: {alpha: 1, beta: 2}
        - coefficient: 2.186364732531771e-10
          powers: {beta: 4}
        - coefficient: -2.422679123803938e-09
          powers: {alpha: 1, beta: 4}
        - coefficient: -1.4490171768450137e-09
          powers: {alpha: 2, beta: 2}
        - coefficient: 6.592163848624547e-09
          powers: {alpha: 2, beta: 4}
      - - coefficient: 0.3362710825090715
          powers: {beta: 1}
        - coefficient: -0.4483034319531821
          powers: {alpha: 1, beta: 1}
        - coefficient: 2.390879215068558
          powers: {beta: 3}
        - coefficient: -23.778649247470657
          powers: {beta: 5}
        - coefficient: 48.612270654886764
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.07729705319630453
          powers: {alpha: 2, beta: 1}
        - coefficient: -7.0590089202872175
          powers: {alpha: 1, beta: 3}
        - coefficient: 48.02431968737687
          powers: {beta: 7}
        - coefficient: -62.703332570452915
          powers: {alpha: 1, beta: 7}
        - coefficient: -12.855067586176352
          powers: {alpha: 2, beta: 3}
        - coefficient: -327.98995357818865
          powers: {alpha: 2, beta: 7}
        - coefficient: 129.71915856307106
          powers: {alpha: 2, beta: 5}
        - coefficient: -8.040076310978223e-09
          powers: {beta: 4}
        - coefficient: 5.3898710395340484e-08
          powers: {alpha: 1, beta: 4}
        - coefficient: -8.995645632440087e-08
          powers: {alpha: 2, beta: 4}
        - coefficient: 1.5880587643784247e-08
          powers: {beta: 6}
        - coefficient: -1.0610288544395413e-07
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.7641068873459817e-07
          powers: {alpha: 2, beta: 6}
        - coefficient: 9.67764885640579e-10
          powers: {beta: 2}
        - coefficient: -6.504906327612641e-09
          powers: {alpha: 1, beta: 2}
        - coefficient: 1.0889384190295784e-08
          powers: {alpha: 2, beta: 2}
      - - coefficient: 0.3117031301099
          powers: {beta: 1}
        - coefficient: 0.022924604831453158
          powers: {alpha: 1, beta: 1}
        - coefficient: 5.845818696782687
          powers: {beta: 3}
        - coefficient: -37.618490651846834
          powers: {alpha: 1, beta: 3}
        - coefficient: 137.6220357970992
          powers: {beta: 7}
        - coefficient: -727.8576694744903
          powers: {alpha: 1, beta: 7}
        - coefficient: 858.5590829224249
          powers: {alpha: 2, beta: 7}
        - coefficient: -56.02415878687458
          powers: {beta: 5}
        - coefficient: 47.18527832293377
          powers: {alpha: 2, beta: 3}
        - coefficient: 317.42401583092504
          powers: {alpha: 1, beta: 5}
        - coefficient: -382.88062506203323
          powers: {alpha: 2, beta: 5}
        - coefficient: -1.0906367948716653
          powers: {alpha: 2, beta: 1}
        - coefficient: 2.794391816012832e-08
          powers: {beta: 4}
        - coefficient: -3.814072603685618e-08
          powers: {beta: 6}
        - coefficient: -4.202354690095011e-09
          powers: {beta: 2}
        - coefficient: 2.1779160447628548e-08
          powers: {alpha: 1, beta: 2}
        - coefficient: -2.8160970731693265e-08
          powers: {alpha: 2, beta: 2}
        - coefficient: 1.9687409405819036e-07
          powers: {alpha: 1, beta: 6}
        - coefficient: -2.535273457791848e-07
          powers: {alpha: 2, beta: 6}
        - coefficient: -1.4465118027290304e-07
          powers: {alpha: 1, beta: 4}
        - coefficient: 1.868141814682086e-07
          powers: {alpha: 2, beta: 4}
      - - coefficient: -4.110426623535082
          powers: {beta: 3}
        - coefficient: 0.31813488666576883
          powers: {beta: 1}
        - coefficient: -0.10819649279995588
          powers: {alpha: 1, beta: 1}
        - coefficient: 1.3190902986383255
          powers: {alpha: 1, beta: 3}
        - coefficient: 18.038551944833845
          powers: {beta: 5}
        - coefficient: -0.8159215202454452
          powers: {alpha: 2, beta: 1}
        - coefficient: -39.79335172320493
          powers: {beta: 7}
        - coefficient: 9.81387620291433
          powers: {alpha: 2, beta: 3}
        - coefficient: 1.1972488412603621
          powers: {alpha: 1, beta: 5}
        - coefficient: 22.446438921291037
          powers: {alpha: 1, beta: 7}
        - coefficient: 62.20363738288999
          powers: {alpha: 2, beta: 7}
        - coefficient: -43.41542356983577
          powers: {alpha: 2, beta: 5}
        - coefficient: -2.8854157371831184e-07
          powers: {beta: 6}
        - coefficient: 6.020203662177638e-08
          powers: {beta: 4}
        - coefficient: 1.3042672645648445e-09
          powers: {beta: 2}
        - coefficient: -2.835841835491993e-07
          powers: {alpha: 1, beta: 4}
        - coefficient: 1.2920346548140645e-06
          powers: {alpha: 1, beta: 6}
        - coefficient: -2.788338255623776e-09
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.4417504764591666e-06
          powers: {alpha: 2, beta: 6}
        - coefficient: 3.307300159292022e-07
          powers: {alpha: 2, beta: 4}
      - - coefficient: 2.3173785815700327
          powers: {beta: 1}
        - coefficient: -5.882655181936852
          powers: {alpha: 1, beta: 1}
        - coefficient: -615.2734239348812
          powers: {beta: 7}
        - coefficient: -41.35622172843065
          powers: {beta: 3}
        - coefficient: 138.6093818107011
          powers: {alpha: 1, beta: 3}
        - coefficient: 292.5317682161967
          powers: {beta: 5}
        - coefficient: 2268.077883324751
          powers: {alpha: 1, beta: 7}
        - coefficient: 2.937793886723349
          powers: {alpha: 2, beta: 1}
        - coefficient: -1044.4044630148917
          powers: {alpha: 1, beta: 5}
        - coefficient: -117.15445016002037
          powers: {alpha: 2, beta: 3}
        - coefficient: 957.2161768488739
          powers: {alpha: 2, beta: 5}
        - coefficient: -2138.3289127812495
          powers: {alpha: 2, beta: 7}
        - coefficient: 6.529807015136824e-06
          powers: {beta: 6}
        - coefficient: 2.10217997191862e-07
          powers: {beta: 2}
        - coefficient: -2.4674597287682827e-06
          powers: {beta: 4}
        - coefficient: -7.578769476732439e-07
          powers: {alpha: 1, beta: 2}
        - coefficient: 6.823804019577925e-07
          powers: {alpha: 2, beta: 2}
        - coefficient: 8.878910402557515e-06
          powers: {alpha: 1, beta: 4}
        - coefficient: -7.979537548404114e-06
          powers: {alpha: 2, beta: 4}
        - coefficient: -2.346688785591304e-05
          powers: {alpha: 1, beta: 6}
        - coefficient: 2.106315508896256e-05
          powers: {alpha: 2, beta: 6}
      - - coefficient: -1.0105156390649368
          powers: {beta: 1}
        - coefficient: 66.8074866628296
          powers: {beta: 3}
        - coefficient: 2.5865923713532144
          powers: {alpha: 1, beta: 1}
        - coefficient: -174.4377751599973
          powers: {alpha: 1, beta: 3}
        - coefficient: -2.0454871683507356
          powers: {alpha: 2, beta: 1}
        - coefficient: 1311.1006075411206
          powers: {beta: 7}
        - coefficient: -3435.607538419741
          powers: {alpha: 1, beta: 7}
        - coefficient: 2063.7318101809524
          powers: {alpha: 2, beta: 7}
        - coefficient: -579.3149863396119
          powers: {beta: 5}
        - coefficient: 1516.0550094148996
          powers: {alpha: 1, beta: 5}
        - coefficient: -910.1131845899206
          powers: {alpha: 2, beta: 5}
        - coefficient: 106.93076582394173
          powers: {alpha: 2, beta: 3}
        - coefficient: -3.125176170070582e-05
          powers: {beta: 6}
        - coefficient: 1.2146386441908603e-05
          powers: {beta: 4}
        - coefficient: -1.0757454999529257e-06
          powers: {beta: 2}
        - coefficient: 9.62542263626345e-05
          powers: {alpha: 1, beta: 6}
        - coefficient: -7.405752325621989e-05
          powers: {alpha: 2, beta: 6}
        - coefficient: -3.738048565600824e-05
          powers: {alpha: 1, beta: 4}
        - coefficient: 2.873670555623348e-05
          powers: {alpha: 2, beta: 4}
        - coefficient: 3.306835586275468e-06
          powers: {alpha: 1, beta: 2}
        - coefficient: -2.539188305132589e-06
          powers: {alpha: 2, beta: 2}
      - - coefficient: -5.76142448069113
          powers: {beta: 1}
        - coefficient: 212.233000212944
          powers: {beta: 3}
        - coefficient: 3852.6450981367243
          powers: {beta: 7}
        - coefficient: -1725.0522576909634
          powers: {beta: 5}
        - coefficient: 16.831477332583546
          powers: {alpha: 1, beta: 1}
        - coefficient: -627.2871317501146
          powers: {alpha: 1, beta: 3}
        - coefficient: 5059.1404087091305
          powers: {alpha: 1, beta: 5}
        - coefficient: -11196.770899651377
          powers: {alpha: 1, beta: 7}
        - coefficient: -12.753571143728221
          powers: {alpha: 2, beta: 1}
        - coefficient: 7996.453002872346
          powers: {alpha: 2, beta: 7}
        - coefficient: 458.9825470810036
          powers: {alpha: 2, beta: 3}
        - coefficient: -3648.339992045078
          powers: {alpha: 2, beta: 5}
        - coefficient: 5.325900109703658e-05
          powers: {beta: 6}
        - coefficient: -0.0001424511424708557
          powers: {alpha: 1, beta: 6}
        - coefficient: 9.515957400394559e-05
          powers: {alpha: 2, beta: 6}
        - coefficient: -1.8807530713543422e-05
          powers: {beta: 4}
        - coefficient: 5.028925400001387e-05
          powers: {alpha: 1, beta: 4}
        - coefficient: -3.358436208244485e-05
          powers: {alpha: 2, beta: 4}
        - coefficient: 1.4277925692682227e-06
          powers: {beta: 2}
        - coefficient: -3.815682150448694e-06
          powers: {alpha: 1, beta: 2}
        - coefficient: 2.5468680013323177e-06
          powers: {alpha: 2, beta: 2}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: blended
      name: Cn_aileron
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.03172592553172325
          powers: {aileron: 1}
        - coefficient: 1.272896807439688
          powers: {aileron: 1, beta: 3}
        - coefficient: 7.188297494447567
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -0.07862281203198292
          powers: {aileron: 1, beta: 1}
        - coefficient: -0.3294589879977602
          powers: {aileron: 1, alpha: 2, beta: 3}
      - - coefficient: -0.028371217559856467
          powers: {aileron: 1}
        - coefficient: 0.3166851214879259
          powers: {aileron: 1, beta: 3}
        - coefficient: -1.4479642391341812
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -0.026572845068007146
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.1328775652387595
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 0.057670673809228676
          powers: {aileron: 1, alpha: 1}
        - coefficient: 0.791652164969256
          powers: {aileron: 1, alpha: 2, beta: 3}
      - - coefficient: -0.028833268557088006
          powers: {aileron: 1}
        - coefficient: 0.251866311445271
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.04098650268489423
          powers: {aileron: 1, alpha: 1}
        - coefficient: -0.01404890248636648
          powers: {aileron: 1, beta: 1}
        - coefficient: -0.25533258894141186
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -0.01894070543637844
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -13.40068188517424
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 2.619501828439503
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -0.0007220191127935927
          powers: {aileron: 1, beta: 2}
        - coefficient: 0.04035644296082897
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -0.4458378995288218
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: -0.0808837639669917
          powers: {aileron: 1, alpha: 2}
      - - coefficient: -0.027972621911639968
          powers: {aileron: 1}
        - coefficient: 0.21483399840201317
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.02246725434189015
          powers: {aileron: 1, alpha: 1}
        - coefficient: -0.013778240700600033
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.22850407423173183
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -0.9564040302105404
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -1.1044208226968406
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -0.004071007086796838
          powers: {aileron: 1, beta: 2}
        - coefficient: 0.041492977681856544
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: 0.12234737688056403
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: 0.039475205516420295
          powers: {aileron: 1, alpha: 2}
        - coefficient: 4.729674731001412
          powers: {aileron: 1, alpha: 2, beta: 3}
      - - coefficient: -0.03071174959681083
          powers: {aileron: 1}
        - coefficient: -0.08902122482438779
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.0488738932046515
          powers: {aileron: 1, alpha: 1}
        - coefficient: 0.4521360891887155
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 0.34122968154318484
          powers: {aileron: 1, beta: 3}
        - coefficient: -0.7469687018823554
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -0.025999288847636033
          powers: {aileron: 1, alpha: 2}
        - coefficient: 0.07716475536790544
          powers: {aileron: 1, beta: 2}
        - coefficient: -0.4521382846362668
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -1.7128516567815537
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 0.2843763184766883
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: 0.290581606866581
          powers: {aileron: 1, alpha: 2, beta: 2}
      - - coefficient: -0.06299056683389166
          powers: {aileron: 1}
        - coefficient: -0.2142996127420547
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.15933776120508805
          powers: {aileron: 1, alpha: 1}
        - coefficient: 1.7759816365589112
          powers: {aileron: 1, beta: 3}
        - coefficient: -7.623253255972983
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 3.6937466326765707
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 1.1560205813846554
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -0.5839495376238916
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: 0.02397433303265942
          powers: {aileron: 1, alpha: 2}
        - coefficient: -0.06394876604395039
          powers: {aileron: 1, beta: 2}
        - coefficient: 0.3946559724552381
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -0.912832824783064
          powers: {aileron: 1, alpha: 2, beta: 2}
      - - coefficient: -0.0856388496284277
          powers: {aileron: 1}
        - coefficient: 0.26816080180852536
          powers: {aileron: 1, alpha: 1}
        - coefficient: 0.9059626984647365
          powers: {aileron: 1, beta: 1}
        - coefficient: -3.0428355015784248
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -2.978276414535343
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.18776359802193754
          powers: {aileron: 1, beta: 2}
        - coefficient: -0.10280751460272794
          powers: {aileron: 1, alpha: 2}
        - coefficient: 11.256106143280833
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -11.551811845773644
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 2.2815680153072764
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -1.4583072564069957
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: 2.368554859592914
          powers: {aileron: 1, alpha: 2, beta: 2}
      - - coefficient: 0.05927894478830921
          powers: {aileron: 1}
        - coefficient: 5.826204124433812
          powers: {aileron: 1, beta: 3}
        - coefficient: -0.25241350246165706
          powers: {aileron: 1, alpha: 1}
        - coefficient: -1.2698870734839975
          powers: {aileron: 1, beta: 1}
        - coefficient: 5.601370806619042
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -6.168943544679494
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -26.837252844404595
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -1.3102728894029085
          powers: {aileron: 1, beta: 2}
        - coefficient: 5.627077729199192
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -6.066902961994317
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: 29.836338974330353
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 0.3324302566421412
          powers: {aileron: 1, alpha: 2}
      - - coefficient: -0.049685349959777185
          powers: {aileron: 1}
        - coefficient: -0.1825803692721087
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.12683223617161196
          powers: {aileron: 1, alpha: 1}
      - - coefficient: 0.10536290843757745
          powers: {aileron: 1}
        - coefficient: -4.915354751809818
          powers: {aileron: 1, beta: 3}
        - coefficient: -0.146000608267866
          powers: {aileron: 1, alpha: 1}
        - coefficient: 0.9226055514397709
          powers: {aileron: 1, beta: 1}
        - coefficient: -2.7399109971426188
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -0.1924693049276927
          powers: {aileron: 1, beta: 2}
        - coefficient: 0.5878469006613648
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -0.44937900178382045
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: 0.03126318260592246
          powers: {aileron: 1, alpha: 2}
        - coefficient: 13.735387760998059
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 2.0433572124997768
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -9.951142509482061
          powers: {aileron: 1, alpha: 2, beta: 3}
      - - coefficient: -0.04765023693996613
          powers: {aileron: 1}
        - coefficient: 1.5561287458659874
          powers: {aileron: 1, beta: 3}
        - coefficient: -0.3489037198918434
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.09667492471433294
          powers: {aileron: 1, alpha: 1}
        - coefficient: -0.0025973946162124706
          powers: {aileron: 1, alpha: 2}
        - coefficient: 0.7301009800430964
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -3.520390468915696
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 0.13374923807126943
          powers: {aileron: 1, beta: 2}
        - coefficient: -0.22914658558037734
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: 1.5198077847086482
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: -0.32481747933683325
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: 0.05313635598186707
          powers: {aileron: 1, alpha: 2, beta: 2}
      validity:
        aileron: [-0.3752457891787809, 0.3752457891787809]
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: blended
      name: Cn_rudder
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.0815879562539306
          powers: {rudder: 1}
        - coefficient: 0.3008312691228658
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.8732537173002624
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -4.494843439299568
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.08261392209187107
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.03008082331623454
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.8714855872146898
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.9567913865869586
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.024051553051520645
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.03431426071289099
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.45200542337469607
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.08035992430283972
          powers: {rudder: 1}
        - coefficient: 0.2637456702785789
          powers: {beta: 3, rudder: 1}
        - coefficient: 3.104784466911555
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 19.16510045343803
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.022882807165061546
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.04679867092632016
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.019641986977076437
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.6615636850926512
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -4.202127236659047
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: -0.08176040932591855
          powers: {rudder: 1}
        - coefficient: 0.17440140302328996
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.03130360992861883
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.08139472896648955
          powers: {rudder: 1}
        - coefficient: 0.18795359452202295
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.024422460537326905
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.06431532879180832
          powers: {rudder: 1}
        - coefficient: 0.17516774618377645
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.07689113641404616
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.03277155080185127
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.41244618281064
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.1497047762643993
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.6509754657369506
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 1.511301685958328
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.7637234904551036
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.3504772680119008
          powers: {alpha: 2, rudder: 1}
        - coefficient: -1.2373317667135484
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -3.856258571589946
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -0.09346463428330697
          powers: {rudder: 1}
        - coefficient: -0.10082845540203932
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.15982801309153863
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.6295412929183107
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.16088065859248415
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.5616910056508997
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.5805989476116261
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 1.1617267275615106
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.08573729523229563
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.6148541984657521
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.6129624574203533
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.13401322252369732
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.07775226683912274
          powers: {rudder: 1}
        - coefficient: 0.2144067443608745
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.16630580934517109
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.6764097823297033
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.22521998153282993
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.56175500187717
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.27363060434641673
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.42450105787629056
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.9619251827939331
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.02239101757381542
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.09816308639336309
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.04889828084508296
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.08339690489386123
          powers: {rudder: 1}
        - coefficient: 0.15095406846940776
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.5132851806688583
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.2481866585498558
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.16800189354851108
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.2809065082472783
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.1307015280369332
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.01680672924920166
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.011815562302851643
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.0942844068199636
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.14941913092754588
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.21336825320824768
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -0.12481153072443876
          powers: {rudder: 1}
        - coefficient: 0.4091634059865642
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.1331978565457382
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.08864623239037443
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.5809662090929018
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.2250872980557661
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.002006697121286731
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.10212186917372444
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.177502261755685
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.02038611912299253
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.4875391372532036
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.18115015350321084
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -0.2013983637512898
          powers: {rudder: 1}
        - coefficient: 0.21842313857604473
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.6625086020792249
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.9175401575988462
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.7255537769001787
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -2.4687198932597867
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.005221059108395661
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.47833255245461304
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -0.12145187749557755
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.10019572547577843
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.15922556062826018
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.22041255667318754
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: -0.24896255649089669
          powers: {rudder: 1}
        - coefficient: 0.27710146227757176
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.2537902208919504
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.33271661682780534
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.05603508139481711
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.10220381467260407
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.0410000346779771
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.27847957010758606
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.1370803125695206
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.00841587807621358
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.9823809179727072
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -0.21640553916967822
          powers: {alpha: 2, beta: 1, rudder: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: Cn_p_hat
      terms:
      - coefficient: 0.2762780447036875
        powers: {alpha: 2, p_hat: 1}
      - coefficient: -14.159528203257901
        powers: {alpha: 6, p_hat: 1}
      - coefficient: -0.5317440543026835
        powers: {alpha: 1, p_hat: 1}
      - coefficient: 0.030512335942704742
        powers: {p_hat: 1}
      - coefficient: 11.736008600813063
        powers: {alpha: 3, p_hat: 1}
      - coefficient: -32.32832728147403
        powers: {alpha: 4, p_hat: 1}
      - coefficient: 34.55514135547159
        powers: {alpha: 5, p_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        p_hat: [-0.1, 0.1]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: Cn_r_hat
      blend_input: alpha
      centers: [-0.1308996938995747, -0.04363323129985824, 0.04363323129985824, 0.1308996938995747, 0.2181661564992912,
        0.30543261909900765, 0.39269908169872414, 0.4799655442984406, 0.5672320068981571, 0.6544984694978736,
        0.7417649320975901]
      width: 0.02181661564992912
      pieces:
      - - coefficient: -0.3720466559142264
          powers: {r_hat: 1}
      - - coefficient: -0.36957386291441346
          powers: {r_hat: 1}
      - - coefficient: -0.38303444742396053
          powers: {r_hat: 1}
      - - coefficient: -0.37856074681298624
          powers: {r_hat: 1}
      - - coefficient: -0.1974401285013721
          powers: {r_hat: 1}
        - coefficient: -0.9799398777386112
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.16559392470476192
          powers: {r_hat: 1}
        - coefficient: -1.0988613298841539
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.43282029866803723
          powers: {r_hat: 1}
        - coefficient: -0.3374761774178833
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.588215051354024
          powers: {r_hat: 1}
      - - coefficient: -1.5319154141277318
          powers: {r_hat: 1}
        - coefficient: 3.726277552380501
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -3.7210935498522177
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 2.5842054693610486
          powers: {r_hat: 1}
        - coefficient: -6.134463297891637
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 1.4060004047254222
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -1.5069270521389948
          powers: {r_hat: 1}
        - coefficient: -0.43541089425466123
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 1.636227002277125
          powers: {alpha: 2, r_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        r_hat: [-0.1, 0.1]
      saturation:
        alpha: [-0.17453292519943295, 0.7853981633974483]
      scale: 1.0
  min_airspeed: 1.0
gravity: {model: constant, g: 32.17}
atmosphere: {model: stevens-lewis}
