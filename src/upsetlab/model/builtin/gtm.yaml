# NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF, alpha -5..30 deg, beta +-10 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py gtm   (about 15 s)
# Identified from the reference table model 'gtm-tables' (data in ../shared/data,
# not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward
# selection, fewest terms meeting an error budget per part); parts the stall makes too
# nonlinear for one polynomial are Gaussian-blended in alpha (pieces fitted in alpha-c_i).
# Validity box (rad; rates non-dimensional): alpha [-0.08727, 0.5236], beta [-0.1745, 0.1745], p_hat [-0.075, 0.075], q_hat [-0.005, 0.005], r_hat [-0.075, 0.075], elevator [-0.3491, 0.1745], aileron [-0.1745, 0.1745], rudder [-0.1745, 0.1745]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 4.90 %, 353 terms, cond 1713  (static:b77, elevator:b104, aileron:b77, rudder:p3, q_hat:b92)
#   CY: 3.18 %, 13 terms, cond 11  (static:p2, aileron:p1, rudder:p2, p_hat:p3, r_hat:p5)
#   CZ: 1.83 %, 46 terms, cond 31  (static:b41, elevator:p2, q_hat:p3)
#   Cl: 2.67 %, 119 terms, cond 936  (static:b34, aileron:p8, rudder:p3, p_hat:b40, r_hat:b34)
#   Cm: 2.80 %, 114 terms, cond 329  (static:b44, elevator:b57, aileron:p1, q_hat:p12)
#   Cn: 2.62 %, 129 terms, cond 1778  (static:b32, rudder:p9, p_hat:b51, r_hat:b37)
# Total 774 terms. Mass, geometry, effectors and engines as in the reference
# model; sign conventions and limits as there (see its provenance).
schema: upsetlab.aircraft/1
name: gtm
description: NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF
provenance: 'Identified by upsetlab scripts/build_models.py from the reference model ''gtm_tables'' (gtm_t2/T2_polynomial_aerodatabase.mat
  and gtm_t2/gtm_t2_parameters.txt (nasa/GTM_DesignSim, NOSA 1.3, LAR-17625). Elevator: dC3_ele at stab
  = 0 for all four segments together; aileron: right table plus left by mirror symmetry; rudder: positive
  deflections by mirror symmetry; rate tables less their zero-rate values (max |offset| removed: dC3_p
  0.0262, dC3_q 0.0504, dC3_r 0.0212); dC3_sym is all zero (base lateral data already antisymmetric in
  beta; 0 nonzero flags). Omitted: dC6_w (coning), spoilers, flaps, landing gear, stabilizer trim (fixed
  at 0), damage cases.)'
units: {system: US, angles: rad}
mass:
  mass: 1.7949275812768073
  inertia: {Ixx: 1.221, Iyy: 4.655, Izz: 5.587, Ixy: 0.006, Ixz: 0.274, Iyz: 0.0}
  cg: [-4.74748, -0.0118, -0.9761]
geometry:
  S: 5.9018
  b: 6.8488
  cbar: 0.9153
  moment_reference: [-4.77503, 0.0, -0.9401]
  mac_leading_edge_x: -4.5462
effectors:
- name: thrust
  unit: force
  min: 0.0
  max: 30.6304
  sign_convention: total thrust of both engines (lbf), split equally; max = 2 x static thrust at 100 %
    handle
  state: {mode: nominal}
- name: elevator
  unit: angle
  min: -0.5235987755982988
  max: 0.3490658503988659
  rate_limit: 5.235987755982989
  time_constant: 0.03183098861837907
  sign_convention: trailing edge down positive (all 4 segments)
  state: {mode: nominal}
- name: aileron
  unit: angle
  min: -0.3490658503988659
  max: 0.3490658503988659
  rate_limit: 5.235987755982989
  time_constant: 0.03183098861837907
  sign_convention: right aileron trailing edge down and left trailing edge up positive (negative rolling
    moment)
  state: {mode: nominal}
- name: rudder
  unit: angle
  min: -0.5235987755982988
  max: 0.5235987755982988
  rate_limit: 5.235987755982989
  time_constant: 0.03183098861837907
  sign_convention: trailing edge left positive (nose-left yaw)
  state: {mode: nominal}
engines:
- name: engine_left
  position: [-4.32525, -1.1833333333333333, -0.6425]
  orientation: [0.0, 0.034557519189487726, 0.03874630939427412]
  thrust: {kind: direct, control: thrust, fraction: 0.5}
  angular_momentum: 0.0
  state: nominal
- name: engine_right
  position: [-4.32525, 1.1833333333333333, -0.6425]
  orientation: [0.0, 0.034033920413889425, -0.020594885173533087]
  thrust: {kind: direct, control: thrust, fraction: 0.5}
  angular_momentum: 0.0
  state: nominal
aerodynamics:
  axes: body
  moment_axes: body
  coefficients:
    CX:
    - kind: blended
      name: CX_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988]
      width: 0.030543261909900764
      pieces:
      - - coefficient: -0.04577690354740243
          powers: {}
        - coefficient: -0.8274740757800412
          powers: {alpha: 1}
        - coefficient: -9.396541766267417
          powers: {alpha: 2}
        - coefficient: -41.62852239966073
          powers: {alpha: 3}
        - coefficient: 0.058661120477917966
          powers: {beta: 2}
      - - coefficient: -0.029860892100703768
          powers: {}
        - coefficient: -0.09996012218615909
          powers: {alpha: 1}
        - coefficient: 8.287262076036882
          powers: {alpha: 2}
        - coefficient: 0.11844682753127936
          powers: {beta: 2}
        - coefficient: -0.28962591197719256
          powers: {alpha: 1, beta: 2}
        - coefficient: 15.775008923176399
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.002478593520875522
          powers: {beta: 1}
        - coefficient: -0.13464887561311345
          powers: {alpha: 1, beta: 1}
        - coefficient: -4.633491511170716
          powers: {alpha: 2, beta: 1}
        - coefficient: -82.0327809815483
          powers: {alpha: 3, beta: 1}
      - - coefficient: 0.40760976613678834
          powers: {}
        - coefficient: -31.237535698941834
          powers: {alpha: 1}
        - coefficient: 543.5842362491195
          powers: {alpha: 2}
        - coefficient: -5284.199227776445
          powers: {alpha: 3}
        - coefficient: -0.440394013599968
          powers: {beta: 2}
        - coefficient: 10.19116608280729
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.42780966919976454
          powers: {beta: 1}
        - coefficient: -9.962220081159774
          powers: {alpha: 1, beta: 1}
      - - coefficient: 4.801772691335465
          powers: {}
        - coefficient: 33.583774932868955
          powers: {alpha: 1}
        - coefficient: 15.109291885122731
          powers: {alpha: 2}
        - coefficient: 4.925150054679189
          powers: {beta: 1}
        - coefficient: -3303.401637027403
          powers: {alpha: 3}
        - coefficient: -37.3354470178792
          powers: {alpha: 1, beta: 1}
        - coefficient: -3.798969787799289
          powers: {beta: 2}
        - coefficient: 27.83933757889835
          powers: {alpha: 1, beta: 2}
        - coefficient: -68.07819634660923
          powers: {alpha: 2, beta: 1}
      - - coefficient: 5.933656917194048
          powers: {}
        - coefficient: 17.551917194757348
          powers: {alpha: 1}
        - coefficient: 113.82511608666717
          powers: {alpha: 2}
        - coefficient: -1687.0821674340514
          powers: {alpha: 3}
        - coefficient: 13.453154770630164
          powers: {beta: 1}
        - coefficient: -41.98211641303646
          powers: {alpha: 1, beta: 1}
        - coefficient: -292.30880435921716
          powers: {alpha: 2, beta: 1}
        - coefficient: 453.20542834874414
          powers: {alpha: 3, beta: 1}
        - coefficient: -1.4561426689878583
          powers: {beta: 2}
      - - coefficient: -1.8915419367077468
          powers: {}
        - coefficient: 49.390663423145206
          powers: {alpha: 1}
        - coefficient: -128.2018167301001
          powers: {alpha: 2}
        - coefficient: -82.26314119279289
          powers: {alpha: 3}
        - coefficient: 12.669459454472152
          powers: {beta: 1}
        - coefficient: -19.103530236798026
          powers: {alpha: 1, beta: 1}
        - coefficient: -178.41616946592114
          powers: {alpha: 2, beta: 1}
        - coefficient: 8.12508307674555
          powers: {beta: 2}
        - coefficient: -41.80496336512101
          powers: {alpha: 1, beta: 2}
      - - coefficient: -1.3085664219425603
          powers: {}
        - coefficient: 1.4141281611744392
          powers: {alpha: 1}
        - coefficient: 20.831508248362805
          powers: {alpha: 2}
        - coefficient: 20.037008091436107
          powers: {beta: 1}
        - coefficient: -114.29937586505115
          powers: {alpha: 1, beta: 1}
        - coefficient: 165.0596617064279
          powers: {alpha: 2, beta: 1}
        - coefficient: 10.59536173022955
          powers: {beta: 2}
        - coefficient: -40.78365601742412
          powers: {alpha: 1, beta: 2}
      - - coefficient: -1.3352078516186436
          powers: {}
        - coefficient: 1.032317121995921
          powers: {alpha: 1}
        - coefficient: 9.734292681848787
          powers: {alpha: 2}
        - coefficient: 4.09154902031623
          powers: {beta: 2}
        - coefficient: -11.586730930680028
          powers: {alpha: 1, beta: 2}
      - - coefficient: -0.5010558842177246
          powers: {}
        - coefficient: -2.0069032035085024
          powers: {alpha: 1}
        - coefficient: 20.705920727360624
          powers: {alpha: 2}
        - coefficient: 0.165693870250805
          powers: {beta: 2}
        - coefficient: -31.87475391423874
          powers: {alpha: 3}
      - - coefficient: 0.3998256896067301
          powers: {}
        - coefficient: -2.6616932535846725
          powers: {alpha: 1}
        - coefficient: 0.08517505336899028
          powers: {beta: 2}
        - coefficient: 5.784191741055398
          powers: {alpha: 2}
        - coefficient: -4.1623377172605105
          powers: {alpha: 3}
      - - coefficient: -0.08197507152030345
          powers: {}
        - coefficient: 0.31948206730755496
          powers: {alpha: 1}
        - coefficient: -0.32826539408305816
          powers: {alpha: 2}
        - coefficient: 0.06078971804943653
          powers: {beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: blended
      name: CX_elevator
      blend_input: alpha
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988]
      width: 0.030543261909900764
      pieces:
      - - coefficient: -0.021528350812558147
          powers: {elevator: 1}
        - coefficient: 0.2677039063777051
          powers: {elevator: 3}
        - coefficient: -3.2053076700083554
          powers: {alpha: 1, elevator: 3}
        - coefficient: 0.27856707186389196
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.02804820294330873
          powers: {elevator: 2}
        - coefficient: -0.15314363123714586
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.19412560562598197
          powers: {alpha: 1, elevator: 2}
        - coefficient: 1.186934855011645
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.3561769333431644
          powers: {beta: 1, elevator: 3}
      - - coefficient: -0.022102322518918412
          powers: {elevator: 1}
        - coefficient: 0.3446380725692814
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.2812754412920458
          powers: {elevator: 3}
        - coefficient: 0.021976917376469018
          powers: {elevator: 2}
        - coefficient: -0.12616170501356266
          powers: {alpha: 1, elevator: 2}
        - coefficient: -2.6619958959664705
          powers: {alpha: 1, elevator: 3}
        - coefficient: -0.36055802559429545
          powers: {beta: 1, elevator: 3}
        - coefficient: 24.766099178026995
          powers: {alpha: 2, elevator: 3}
        - coefficient: -0.16560382892562825
          powers: {beta: 1, elevator: 2}
      - - coefficient: -0.06617189871602007
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.025318464995994317
          powers: {elevator: 1}
        - coefficient: 0.48628338709617575
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.15874444550789535
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.43326852105449326
          powers: {elevator: 3}
        - coefficient: 12.205622845303159
          powers: {alpha: 1, elevator: 3}
        - coefficient: -0.42494645896693345
          powers: {beta: 1, elevator: 3}
        - coefficient: -0.04017610159044795
          powers: {elevator: 2}
        - coefficient: 0.40825514145667174
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -0.13920171010374588
          powers: {elevator: 1}
        - coefficient: 1.4055952731034604
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.43041015118881587
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.07756196973126764
          powers: {elevator: 2}
        - coefficient: -0.7968108524667327
          powers: {beta: 1, elevator: 3}
        - coefficient: -6.514026867721397
          powers: {elevator: 3}
        - coefficient: 55.02216184221218
          powers: {alpha: 1, elevator: 3}
        - coefficient: -0.2518144121599726
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.2644771001641465
          powers: {elevator: 1}
        - coefficient: -0.013497444098441846
          powers: {beta: 1, elevator: 2}
        - coefficient: 0.719823931047575
          powers: {beta: 1, elevator: 4}
        - coefficient: 1.5151187875466219
          powers: {alpha: 1, elevator: 1}
        - coefficient: -14.110443799877494
          powers: {elevator: 3}
        - coefficient: 75.75625613257827
          powers: {alpha: 1, elevator: 3}
        - coefficient: 0.0771485965743974
          powers: {elevator: 2}
        - coefficient: -0.023820282837698645
          powers: {beta: 1, elevator: 1}
      - - coefficient: 0.03394231844252479
          powers: {elevator: 1}
        - coefficient: -9.754056372295075
          powers: {elevator: 2}
        - coefficient: 104.72833661536116
          powers: {alpha: 1, elevator: 2}
        - coefficient: -292.3176089088663
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.8466259561509377
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.07631372475994963
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.7874256417931367
          powers: {elevator: 3}
        - coefficient: 0.22796052520738933
          powers: {alpha: 1, elevator: 3}
      - - coefficient: 0.03376898210301145
          powers: {elevator: 1}
        - coefficient: 1.6573882888677403
          powers: {elevator: 2}
        - coefficient: 7.170734454367527
          powers: {elevator: 3}
        - coefficient: -2.3455838845702286
          powers: {alpha: 1, elevator: 2}
        - coefficient: -26.335580988354728
          powers: {alpha: 1, elevator: 3}
        - coefficient: -10.50625960862492
          powers: {elevator: 4}
        - coefficient: 80.72719128550278
          powers: {alpha: 1, elevator: 4}
        - coefficient: -145.46621274044108
          powers: {alpha: 2, elevator: 4}
        - coefficient: -15.558284185654676
          powers: {beta: 1, elevator: 2}
        - coefficient: 125.50320847447077
          powers: {alpha: 1, beta: 1, elevator: 2}
        - coefficient: -252.80811475992326
          powers: {alpha: 2, beta: 1, elevator: 2}
        - coefficient: -58.55946973011048
          powers: {beta: 1, elevator: 3}
        - coefficient: 448.77408789872095
          powers: {alpha: 1, beta: 1, elevator: 3}
        - coefficient: -869.0972913435419
          powers: {alpha: 2, beta: 1, elevator: 3}
      - - coefficient: -11.660294292707299
          powers: {elevator: 2}
        - coefficient: -0.8596307972187862
          powers: {elevator: 1}
        - coefficient: -1.1765262193611148
          powers: {elevator: 3}
        - coefficient: 3.0056686637737027
          powers: {alpha: 1, elevator: 3}
        - coefficient: 67.8786924316634
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.20779352923580813
          powers: {beta: 2, elevator: 1}
        - coefficient: -101.3935780121292
          powers: {alpha: 2, elevator: 2}
        - coefficient: 8.157340324241968
          powers: {alpha: 1, elevator: 1}
        - coefficient: -24.313694180523783
          powers: {alpha: 2, elevator: 1}
        - coefficient: 23.666445517979646
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 0.04347580049829705
          powers: {elevator: 1}
        - coefficient: -0.22238197499937504
          powers: {elevator: 2}
        - coefficient: -0.7023485273998258
          powers: {elevator: 3}
        - coefficient: 30.363063186763366
          powers: {elevator: 4}
        - coefficient: -224.20286906488013
          powers: {alpha: 1, elevator: 4}
        - coefficient: -0.14780967710450332
          powers: {beta: 2, elevator: 1}
        - coefficient: 545.2550322349368
          powers: {alpha: 2, elevator: 4}
        - coefficient: -430.88858692736835
          powers: {alpha: 3, elevator: 4}
        - coefficient: -0.030844226530545527
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.10023069804029844
          powers: {beta: 1, elevator: 2}
      - - coefficient: 0.04651460993124957
          powers: {elevator: 1}
        - coefficient: -0.21647038176896372
          powers: {elevator: 2}
        - coefficient: -0.5036803157823799
          powers: {elevator: 3}
        - coefficient: -0.7025548029181782
          powers: {alpha: 1, elevator: 3}
        - coefficient: -0.19252041055662697
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.1994974494373463
          powers: {elevator: 4}
        - coefficient: 0.31687628570012943
          powers: {alpha: 1, elevator: 4}
        - coefficient: -1.3117117387859138
          powers: {alpha: 2, elevator: 4}
        - coefficient: -0.022492420401548172
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.07850152203397712
          powers: {beta: 1, elevator: 2}
      - - coefficient: 0.1501493799551497
          powers: {elevator: 1}
        - coefficient: -0.22693091959581144
          powers: {elevator: 2}
        - coefficient: -0.8573537880255873
          powers: {elevator: 3}
        - coefficient: -0.231331767362099
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.4137908043743615
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.40236205228533606
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.019657064592330215
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.17146086520687057
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.3434839159953747
          powers: {beta: 1, elevator: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
        elevator: [-0.3490658503988659, 0.17453292519943295]
      scale: 1.0
    - kind: blended
      name: CX_aileron
      blend_input: alpha
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988]
      width: 0.030543261909900764
      pieces:
      - - coefficient: 0.18064566844007232
          powers: {aileron: 2}
        - coefficient: 5.4448250956691115
          powers: {aileron: 2, alpha: 1}
        - coefficient: 76.85153481341862
          powers: {aileron: 2, alpha: 2}
        - coefficient: 363.10249226282224
          powers: {aileron: 2, alpha: 3}
      - - coefficient: 0.009437318972111336
          powers: {aileron: 2}
        - coefficient: -0.7950454930631371
          powers: {aileron: 2, alpha: 1}
        - coefficient: -36.5123665729082
          powers: {aileron: 2, alpha: 2}
        - coefficient: 0.019466158062280917
          powers: {aileron: 1, beta: 1}
        - coefficient: -63.34675053692826
          powers: {aileron: 2, alpha: 3}
        - coefficient: -0.08571616609175703
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 4.738996794582884
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -382.3563230057933
          powers: {aileron: 1, alpha: 3, beta: 1}
        - coefficient: 0.2378851720585086
          powers: {aileron: 2, beta: 2}
        - coefficient: -20.550876291256774
          powers: {aileron: 2, alpha: 1, beta: 2}
        - coefficient: -462.7907035405471
          powers: {aileron: 2, alpha: 2, beta: 2}
      - - coefficient: 6.679419992003416
          powers: {aileron: 2}
        - coefficient: -183.22030101678632
          powers: {aileron: 2, alpha: 1}
        - coefficient: 0.44929126802227687
          powers: {aileron: 1, beta: 1}
        - coefficient: 106.59606411669806
          powers: {aileron: 2, beta: 2}
        - coefficient: -2649.7034997969517
          powers: {aileron: 2, alpha: 1, beta: 2}
        - coefficient: 1894.8209671989114
          powers: {aileron: 2, alpha: 2}
        - coefficient: -6306.258417905507
          powers: {aileron: 2, alpha: 3}
        - coefficient: 32381.004128987606
          powers: {aileron: 2, alpha: 2, beta: 2}
      - - coefficient: -6.173962650468398
          powers: {aileron: 2}
        - coefficient: 57.30391574326931
          powers: {aileron: 2, alpha: 1}
        - coefficient: -8.25292729789469
          powers: {aileron: 1, beta: 1}
        - coefficient: 122.35327764322552
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -710.8633957607564
          powers: {aileron: 2, beta: 2}
        - coefficient: 585.540352901475
          powers: {aileron: 2, alpha: 1, beta: 2}
        - coefficient: -507.4129123426888
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: 40515.275454170034
          powers: {aileron: 2, alpha: 2, beta: 2}
      - - coefficient: -10.62885614392616
          powers: {aileron: 2}
        - coefficient: -0.4745454779051061
          powers: {aileron: 1, beta: 1}
        - coefficient: 53.616248973439305
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -2200.044364561355
          powers: {aileron: 2, beta: 2}
        - coefficient: 21.548282699862675
          powers: {aileron: 2, alpha: 1}
        - coefficient: 11035.750321106916
          powers: {aileron: 2, alpha: 1, beta: 2}
        - coefficient: 351.7561222873351
          powers: {aileron: 2, alpha: 2}
        - coefficient: -393.9295199486186
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: 1175.149411007342
          powers: {aileron: 1, alpha: 3, beta: 1}
      - - coefficient: -28.460546972531493
          powers: {aileron: 2}
        - coefficient: 20.04603741419719
          powers: {aileron: 2, alpha: 1}
        - coefficient: -10.003053267562272
          powers: {aileron: 1, beta: 1}
        - coefficient: 1024.0955862566843
          powers: {aileron: 2, beta: 2}
        - coefficient: -9703.232329722345
          powers: {aileron: 2, alpha: 1, beta: 2}
        - coefficient: -19215.82639477071
          powers: {aileron: 2, alpha: 2, beta: 2}
        - coefficient: 574.1840246551901
          powers: {aileron: 2, alpha: 2}
        - coefficient: -16.91817223515349
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 353.6149257823927
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: 226211.17825054476
          powers: {aileron: 2, alpha: 3, beta: 2}
      - - coefficient: -25.769707297905548
          powers: {aileron: 2}
        - coefficient: 177.76497721438622
          powers: {aileron: 2, alpha: 1}
        - coefficient: -1163.3764995640522
          powers: {aileron: 2, alpha: 2}
        - coefficient: -36.484194341108854
          powers: {aileron: 1, beta: 1}
        - coefficient: -2544.0166949267223
          powers: {aileron: 2, beta: 2}
        - coefficient: 142.43630493694042
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 3256.656290289779
          powers: {aileron: 2, alpha: 3}
        - coefficient: 8731.58619631937
          powers: {aileron: 2, alpha: 1, beta: 2}
      - - coefficient: 29.24476166046038
          powers: {aileron: 2}
        - coefficient: -324.94838547356227
          powers: {aileron: 2, beta: 2}
        - coefficient: -247.60277093834324
          powers: {aileron: 2, alpha: 1}
        - coefficient: 383.70244522369313
          powers: {aileron: 2, alpha: 2}
        - coefficient: 305.1031929915214
          powers: {aileron: 2, alpha: 3}
        - coefficient: -29.19850931712876
          powers: {aileron: 1, beta: 1}
        - coefficient: 104.43974878686376
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 91.63205005131405
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -450.23897618962434
          powers: {aileron: 1, alpha: 3, beta: 1}
        - coefficient: 878.8038706368554
          powers: {aileron: 2, alpha: 1, beta: 2}
      - - coefficient: -2.896692016901939
          powers: {aileron: 2}
        - coefficient: 7.5009888384655286
          powers: {aileron: 2, alpha: 1}
      - - coefficient: 36.64592556278759
          powers: {aileron: 2}
        - coefficient: -271.01072826286713
          powers: {aileron: 2, alpha: 1}
        - coefficient: 666.5394607894896
          powers: {aileron: 2, alpha: 2}
        - coefficient: -545.1362208365232
          powers: {aileron: 2, alpha: 3}
      - - coefficient: 719.6975021874952
          powers: {aileron: 2, beta: 2}
        - coefficient: -2772.9712234792773
          powers: {aileron: 2, alpha: 1, beta: 2}
        - coefficient: 2666.544840643558
          powers: {aileron: 2, alpha: 2, beta: 2}
      validity:
        aileron: [-0.17453292519943295, 0.17453292519943295]
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: CX_rudder
      terms:
      - coefficient: 0.043156759479943
        powers: {beta: 1, rudder: 1}
      - coefficient: -0.6554573880346027
        powers: {alpha: 2, rudder: 2}
      - coefficient: 0.25115082297238084
        powers: {alpha: 1, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
        rudder: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: blended
      name: CX_q_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988]
      width: 0.030543261909900764
      pieces:
      - - coefficient: 176.12331119941766
          powers: {q_hat: 2}
        - coefficient: 6.365688614768203
          powers: {q_hat: 1}
        - coefficient: 261.23816691593436
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 3182.495096185528
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 13749.111591931356
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: 0.8544038432721954
          powers: {q_hat: 1}
        - coefficient: 108.57106977914101
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 1228.6627030746013
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 230.63742489800876
          powers: {q_hat: 2}
        - coefficient: 65583.07878626612
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -3310.025692096265
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -163524.16227844518
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -5837407.095749605
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -235.38438476007852
          powers: {q_hat: 1}
        - coefficient: 3060.5093300003855
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 5585.54705916322
          powers: {q_hat: 2}
        - coefficient: 300781.69264275976
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 461.0939944332368
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -326497.9932096793
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -8547267.258376077
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 68435471.35507278
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -50831.11331080775
          powers: {q_hat: 3}
        - coefficient: 4138182.189214127
          powers: {alpha: 1, q_hat: 3}
      - - coefficient: 734.4177064515625
          powers: {q_hat: 1}
        - coefficient: 1835.0201730325423
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -4285654.898083598
          powers: {q_hat: 3}
        - coefficient: 26770167.337910656
          powers: {alpha: 1, q_hat: 3}
        - coefficient: 286870223.21781045
          powers: {alpha: 2, q_hat: 3}
        - coefficient: -2850212768.8114505
          powers: {alpha: 3, q_hat: 3}
        - coefficient: -8240.30522491886
          powers: {q_hat: 2}
        - coefficient: -504260.08397292224
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 493587.785699238
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -38901.06671117186
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 364.7039417958881
          powers: {q_hat: 1}
        - coefficient: 174475.6936320385
          powers: {q_hat: 2}
        - coefficient: -335879.46696958697
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -2612934.7905891407
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -14504009.00266323
          powers: {alpha: 3, q_hat: 2}
        - coefficient: 4968230.258783378
          powers: {q_hat: 3}
        - coefficient: 31522837.29025964
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -185646890.6589311
          powers: {alpha: 2, q_hat: 3}
        - coefficient: -820981628.8837975
          powers: {alpha: 3, q_hat: 3}
        - coefficient: 1264.5526880284742
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -14564.277722112236
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: 84.84099103886606
          powers: {q_hat: 1}
        - coefficient: 286181.4031734106
          powers: {q_hat: 2}
        - coefficient: 240283.70022071057
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 787.6815725494135
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -6656580.076752243
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -4262.718242159428
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 16055812.092632374
          powers: {q_hat: 3}
        - coefficient: -64625141.0376755
          powers: {alpha: 1, q_hat: 3}
      - - coefficient: -31.80193627174749
          powers: {q_hat: 1}
        - coefficient: 51645.411763650416
          powers: {q_hat: 2}
        - coefficient: 434.18110388270463
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 636104.1538281975
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -1323666.1179188367
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -866.808278070004
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -4828482.133850867
          powers: {q_hat: 3}
        - coefficient: 67337493.22338541
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -231615204.91927773
          powers: {alpha: 2, q_hat: 3}
        - coefficient: 195623447.3362322
          powers: {alpha: 3, q_hat: 3}
        - coefficient: -6455254.481685647
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -186.58097131275238
          powers: {q_hat: 1}
        - coefficient: 53626.39061276551
          powers: {q_hat: 2}
        - coefficient: 1006.5297154783226
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 39960.48826804401
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -559293.509544834
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -479.10173112454
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -2811.9279325812154
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 152442.45217323944
          powers: {q_hat: 3}
      - - coefficient: 124.59239827602272
          powers: {q_hat: 1}
        - coefficient: 33167.17011728831
          powers: {q_hat: 2}
        - coefficient: -833.9897455556719
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -165189.87602965097
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 1875.9492899465674
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 207629.61601627577
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -1412.468851879354
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: 12557.105847524657
          powers: {q_hat: 2}
        - coefficient: 4.699697611659053
          powers: {q_hat: 1}
        - coefficient: -10.005995003425605
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -90949.44458330394
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 219239.88025038736
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -174065.46542766396
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -16519.758131196955
          powers: {q_hat: 2}
        - coefficient: 92601.1565684381
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 60.61290046361689
          powers: {q_hat: 1}
        - coefficient: -334.64006758781306
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 621.7088931450912
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -391.1884490802154
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -169103.82701369378
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 100396.23410519664
          powers: {alpha: 3, q_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.005, 0.005]
      scale: 1.0
    CY:
    - kind: polynomial
      name: CY_static
      terms:
      - coefficient: -1.0024650690940913
        powers: {beta: 1}
      - coefficient: -2.631186201003462
        powers: {alpha: 5, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: CY_aileron
      terms:
      - coefficient: -0.017110898699231256
        powers: {aileron: 1}
      validity:
        aileron: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: CY_rudder
      terms:
      - coefficient: 0.3362900398982576
        powers: {rudder: 1}
      - coefficient: -0.6935659085000344
        powers: {alpha: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: CY_p_hat
      terms:
      - coefficient: 0.30824856156640623
        powers: {alpha: 1, p_hat: 1}
      - coefficient: 260.4018387258275
        powers: {alpha: 6, p_hat: 1}
      - coefficient: -140.58991040479611
        powers: {alpha: 5, p_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        p_hat: [-0.075, 0.075]
      scale: 1.0
    - kind: polynomial
      name: CY_r_hat
      terms:
      - coefficient: 0.8611540705661369
        powers: {r_hat: 1}
      - coefficient: -94.5293935736797
        powers: {alpha: 6, r_hat: 1}
      - coefficient: 5.989111756348915
        powers: {alpha: 3, r_hat: 1}
      - coefficient: 0.3704032791528985
        powers: {r_hat: 2}
      - coefficient: -9.586902794710992
        powers: {r_hat: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.075, 0.075]
      scale: 1.0
    CZ:
    - kind: blended
      name: CZ_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: 2.45246529640853
          powers: {}
        - coefficient: 46.962020640621354
          powers: {alpha: 1}
        - coefficient: 418.5800770285338
          powers: {alpha: 2}
        - coefficient: 1284.3657546975312
          powers: {alpha: 3}
        - coefficient: -0.20710790731005488
          powers: {beta: 2}
        - coefficient: 6.18941186549568
          powers: {alpha: 1, beta: 2}
      - - coefficient: -1.9822983022214882
          powers: {}
        - coefficient: 25.13763155642622
          powers: {alpha: 1}
        - coefficient: -355.5369944852369
          powers: {alpha: 2}
        - coefficient: 550.0676022579485
          powers: {alpha: 3}
        - coefficient: 0.40830834460648113
          powers: {beta: 2}
        - coefficient: 34.33549086061689
          powers: {alpha: 1, beta: 2}
        - coefficient: 65.68153785580435
          powers: {alpha: 2, beta: 2}
        - coefficient: 1.2438254439089014
          powers: {beta: 4}
      - - coefficient: 7.522033835957111
          powers: {}
        - coefficient: -35.71663745380846
          powers: {alpha: 1}
        - coefficient: -203.50821941278582
          powers: {alpha: 2}
        - coefficient: 1212.7865804198134
          powers: {alpha: 3}
        - coefficient: -35.94172837396002
          powers: {beta: 2}
        - coefficient: 422.5226586384082
          powers: {alpha: 1, beta: 2}
        - coefficient: -1710.8692091756332
          powers: {alpha: 2, beta: 2}
        - coefficient: 2752.4152039683827
          powers: {alpha: 3, beta: 2}
      - - coefficient: -3.659886827696934
          powers: {}
        - coefficient: -16.766624137130638
          powers: {alpha: 1}
        - coefficient: 67.15366907833139
          powers: {alpha: 2}
        - coefficient: 15.96930545487389
          powers: {alpha: 3}
        - coefficient: -5.795742389395301
          powers: {beta: 2}
        - coefficient: -3.161689535944194
          powers: {alpha: 1, beta: 2}
        - coefficient: 86.30761448778506
          powers: {alpha: 2, beta: 2}
        - coefficient: 9.72867592087615
          powers: {alpha: 3, beta: 2}
      - - coefficient: -4.912651942292999
          powers: {}
        - coefficient: 8.166258448039326
          powers: {alpha: 1}
        - coefficient: -29.352056928348954
          powers: {beta: 2}
        - coefficient: 17.21841592683088
          powers: {alpha: 2}
        - coefficient: -40.77174399532633
          powers: {alpha: 3}
        - coefficient: 134.67822871549888
          powers: {alpha: 1, beta: 2}
        - coefficient: -153.1648177572426
          powers: {alpha: 2, beta: 2}
      - - coefficient: 0.4509318492840717
          powers: {}
        - coefficient: -5.138721070797551
          powers: {alpha: 1}
        - coefficient: 1.0111833113250202
          powers: {beta: 2}
        - coefficient: 3.1702532050208507
          powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: CZ_elevator
      terms:
      - coefficient: -0.4441252648074645
        powers: {elevator: 1}
      - coefficient: 0.5038905240718198
        powers: {alpha: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.3490658503988659, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: CZ_q_hat
      terms:
      - coefficient: -26.069202542650814
        powers: {q_hat: 1}
      - coefficient: -98.08916221321603
        powers: {alpha: 1, q_hat: 1}
      - coefficient: 379.98174722112935
        powers: {alpha: 3, q_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.005, 0.005]
      scale: 1.0
    Cl:
    - kind: blended
      name: Cl_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: -0.12033872196933912
          powers: {beta: 1}
        - coefficient: -0.24222016810537195
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.06072817304477697
          powers: {beta: 1}
        - coefficient: 1.162915280800984
          powers: {alpha: 1, beta: 1}
        - coefficient: 7.238603788875521
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.9185820939970839
          powers: {beta: 3}
      - - coefficient: -2.407084854993455
          powers: {beta: 1}
        - coefficient: 23.8562605741135
          powers: {alpha: 1, beta: 1}
        - coefficient: -77.59100101780759
          powers: {alpha: 2, beta: 1}
        - coefficient: -198.4196976406832
          powers: {alpha: 3, beta: 1}
        - coefficient: -17.842416417119633
          powers: {beta: 3}
        - coefficient: 354.247870043876
          powers: {alpha: 1, beta: 3}
        - coefficient: -2594.9362398794133
          powers: {alpha: 2, beta: 3}
        - coefficient: 7260.975700657332
          powers: {alpha: 3, beta: 3}
      - - coefficient: 6.60859191864698
          powers: {beta: 1}
        - coefficient: -6.664683658846602
          powers: {alpha: 1, beta: 1}
        - coefficient: -78.22856024140819
          powers: {alpha: 2, beta: 1}
        - coefficient: 106.10413535417871
          powers: {alpha: 3, beta: 1}
        - coefficient: 4.202596573659001
          powers: {beta: 3}
        - coefficient: 8.51635161171126
          powers: {alpha: 1, beta: 3}
        - coefficient: -1094.930924492545
          powers: {alpha: 2, beta: 3}
        - coefficient: 3622.256871999188
          powers: {alpha: 3, beta: 3}
      - - coefficient: 5.531440814592988
          powers: {beta: 1}
        - coefficient: -12.48759217230551
          powers: {alpha: 1, beta: 1}
        - coefficient: -32.09325963034181
          powers: {alpha: 2, beta: 1}
        - coefficient: -48.924247055951156
          powers: {beta: 3}
        - coefficient: 75.56193547278906
          powers: {alpha: 3, beta: 1}
        - coefficient: -114.14253341627739
          powers: {alpha: 1, beta: 3}
        - coefficient: 1144.6037337188484
          powers: {alpha: 2, beta: 3}
        - coefficient: -1481.1020778800985
          powers: {alpha: 3, beta: 3}
      - - coefficient: -1.646907254295908
          powers: {beta: 1}
        - coefficient: -2.4891078551531236
          powers: {alpha: 1, beta: 1}
        - coefficient: 26.957220617581257
          powers: {alpha: 2, beta: 1}
        - coefficient: -31.37624817551902
          powers: {alpha: 3, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: Cl_aileron
      terms:
      - coefficient: -0.08169716613705391
        powers: {aileron: 1}
      - coefficient: -0.03911161638556322
        powers: {alpha: 1, aileron: 1}
      - coefficient: -30.26655136602774
        powers: {alpha: 4, aileron: 1}
      - coefficient: 0.16503781588360555
        powers: {beta: 1, aileron: 2}
      - coefficient: 1.714017511059915
        powers: {alpha: 2, aileron: 1}
      - coefficient: 0.3174804006692074
        powers: {alpha: 1, beta: 2, aileron: 1}
      - coefficient: 75.20155970667186
        powers: {alpha: 5, aileron: 1}
      - coefficient: -52.962658785313295
        powers: {alpha: 6, aileron: 1}
      validity:
        aileron: [-0.17453292519943295, 0.17453292519943295]
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder
      terms:
      - coefficient: 0.028679703814624796
        powers: {rudder: 1}
      - coefficient: -0.09315879954938636
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.15638410658015653
        powers: {beta: 1, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
        rudder: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: blended
      name: Cl_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: 2.4441120469199804
          powers: {p_hat: 1}
        - coefficient: 27.66158232956904
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -16.463182874831816
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -716.1666471658303
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -0.3826375748578232
          powers: {p_hat: 1}
        - coefficient: 112.27245296598811
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -320.7936214018145
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 10602.72656142924
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -8.802276718025459
          powers: {p_hat: 3}
        - coefficient: -111.88008943747168
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -309.4728924505642
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 5434.093369226132
          powers: {alpha: 3, p_hat: 3}
      - - coefficient: -59.465353025345365
          powers: {p_hat: 1}
        - coefficient: 129.99520085183613
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 1800.0154413714795
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -6639.194635018012
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 272.1846693812119
          powers: {p_hat: 3}
        - coefficient: -4466.461823687711
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 25660.30048496634
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -60428.223402654214
          powers: {alpha: 3, p_hat: 3}
      - - coefficient: -7.748127083241907
          powers: {p_hat: 1}
        - coefficient: 89.05163742419693
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 55.68134896721077
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -841.1000901497118
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 212.94418969426846
          powers: {p_hat: 3}
        - coefficient: -113.4792384442677
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -2597.051745293233
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 4163.165121833963
          powers: {alpha: 3, p_hat: 3}
      - - coefficient: 23.99789678241312
          powers: {p_hat: 1}
        - coefficient: -36.51750734026813
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -180.86698494058064
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 329.7164609649205
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -7.883792330680223
          powers: {p_hat: 2}
        - coefficient: 67.72511719479014
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -191.24210189997842
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 177.65108657763068
          powers: {alpha: 3, p_hat: 2}
      - - coefficient: 3.250550419218933
          powers: {p_hat: 1}
        - coefficient: -39.816406480536834
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 108.01090518633116
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -85.69703849365479
          powers: {alpha: 3, p_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        p_hat: [-0.075, 0.075]
      scale: 1.0
    - kind: blended
      name: Cl_r_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: 0.4576071919788001
          powers: {r_hat: 1}
        - coefficient: 3.365937650051831
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.9244586729045092
          powers: {r_hat: 1}
        - coefficient: 37.686039142450916
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 147.36315418490508
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 3632.8697138164166
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 3.7050437016054873
          powers: {r_hat: 3}
        - coefficient: 65.27478169041552
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 599.9529938608043
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 3794.8566415493465
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 0.00013040696040507782
          powers: {r_hat: 2}
        - coefficient: -0.01079017534635992
          powers: {alpha: 1, r_hat: 2}
        - coefficient: 0.1687076384115422
          powers: {alpha: 2, r_hat: 2}
        - coefficient: -0.6787589944555782
          powers: {alpha: 3, r_hat: 2}
      - - coefficient: -34.39621490976489
          powers: {r_hat: 1}
        - coefficient: 108.60378519690187
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 957.7778441377228
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -4661.114402401748
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -113.40306776639322
          powers: {r_hat: 3}
        - coefficient: 1077.0645940832103
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -3560.8884891913576
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 4057.6099305352336
          powers: {alpha: 3, r_hat: 3}
      - - coefficient: 10.350449438280283
          powers: {r_hat: 1}
        - coefficient: 33.995165634322916
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -84.37332578573789
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -360.2451512995209
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: 20.696640877716014
          powers: {r_hat: 1}
        - coefficient: -42.01849278203803
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -90.51216307674594
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 192.8889608833995
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: 7.701980334647373
          powers: {r_hat: 1}
        - coefficient: -35.69173140359174
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 57.75725143612161
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -32.03072944598145
          powers: {alpha: 3, r_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.075, 0.075]
      scale: 1.0
    Cm:
    - kind: blended
      name: Cm_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: -1.6740378601151118
          powers: {}
        - coefficient: -26.830988269811726
          powers: {alpha: 1}
        - coefficient: -0.8916327858272891
          powers: {beta: 2}
        - coefficient: -96.32614202098956
          powers: {alpha: 2}
      - - coefficient: 0.693021435232916
          powers: {}
        - coefficient: -57.0063332479489
          powers: {alpha: 1}
        - coefficient: 234.23860084059783
          powers: {alpha: 2}
        - coefficient: 1.0018962161201175
          powers: {beta: 2}
        - coefficient: -4706.506005251443
          powers: {alpha: 3}
        - coefficient: 33.97391284779851
          powers: {alpha: 1, beta: 2}
        - coefficient: 147.7073145894566
          powers: {alpha: 2, beta: 2}
        - coefficient: 1955.0024067576421
          powers: {alpha: 3, beta: 2}
      - - coefficient: 22.618583000065133
          powers: {}
        - coefficient: -42.04034121101086
          powers: {alpha: 1}
        - coefficient: -65.83646537230004
          powers: {beta: 2}
        - coefficient: 746.244950266005
          powers: {alpha: 1, beta: 2}
        - coefficient: -4027.0575802304934
          powers: {alpha: 2, beta: 2}
        - coefficient: -741.1934663314559
          powers: {alpha: 2}
        - coefficient: 2225.7310497604976
          powers: {alpha: 3}
        - coefficient: 5867.534186730505
          powers: {alpha: 3, beta: 2}
      - - coefficient: 14.376300353311073
          powers: {}
        - coefficient: -24.520860493769028
          powers: {alpha: 1}
        - coefficient: -338.7467783694069
          powers: {alpha: 2}
        - coefficient: 871.152440569498
          powers: {alpha: 3}
        - coefficient: 234.6276552378836
          powers: {beta: 2}
        - coefficient: -940.8835714633516
          powers: {alpha: 1, beta: 2}
        - coefficient: -2645.820447256619
          powers: {alpha: 2, beta: 2}
        - coefficient: 13085.177493849134
          powers: {alpha: 3, beta: 2}
      - - coefficient: -0.41528746484360884
          powers: {}
        - coefficient: -14.953752411125224
          powers: {alpha: 1}
        - coefficient: 43.84188302304133
          powers: {alpha: 2}
        - coefficient: -413.8435272339499
          powers: {beta: 2}
        - coefficient: -27.493092016731417
          powers: {alpha: 3}
        - coefficient: 700.4180391358985
          powers: {alpha: 1, beta: 2}
        - coefficient: 2911.3283409946953
          powers: {alpha: 2, beta: 2}
        - coefficient: -5620.758463581909
          powers: {alpha: 3, beta: 2}
      - - coefficient: -6.728951828687746
          powers: {}
        - coefficient: 26.76766622951761
          powers: {alpha: 1}
        - coefficient: -37.178402107404544
          powers: {alpha: 2}
        - coefficient: 111.47932559360007
          powers: {beta: 2}
        - coefficient: -175.28161199661434
          powers: {alpha: 1, beta: 2}
        - coefficient: -447.43580702454483
          powers: {alpha: 2, beta: 2}
        - coefficient: 729.3164336806269
          powers: {alpha: 3, beta: 2}
        - coefficient: 15.44056092098052
          powers: {alpha: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: blended
      name: Cm_elevator
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: -2.3707875096000235
          powers: {elevator: 1}
        - coefficient: 1.0712067147132518
          powers: {elevator: 3}
        - coefficient: 0.20350498068932574
          powers: {elevator: 2}
        - coefficient: 0.3771374565527638
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.198984402296503
          powers: {beta: 1, elevator: 1}
        - coefficient: -9.400512050286622
          powers: {alpha: 1, elevator: 1}
        - coefficient: -87.35066956837068
          powers: {alpha: 2, elevator: 1}
        - coefficient: -325.1682540953154
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.3326387293694872
          powers: {beta: 2, elevator: 1}
        - coefficient: -39.72589095734477
          powers: {alpha: 1, elevator: 3}
        - coefficient: -174.03020340708693
          powers: {alpha: 2, elevator: 3}
      - - coefficient: -1.7732162589761191
          powers: {elevator: 1}
        - coefficient: 3.332011761706477
          powers: {elevator: 3}
        - coefficient: -8.651147501807086
          powers: {alpha: 1, elevator: 1}
        - coefficient: 30.355318870697193
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.275646082588431
          powers: {elevator: 2}
        - coefficient: -0.5200746358944196
          powers: {beta: 1, elevator: 2}
        - coefficient: -54.95745709814872
          powers: {alpha: 1, elevator: 3}
        - coefficient: -490.8528906156914
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 2.5643261209652923
          powers: {elevator: 1}
        - coefficient: -34.151565694299855
          powers: {alpha: 1, elevator: 1}
        - coefficient: 37.2517995106725
          powers: {elevator: 3}
        - coefficient: -436.3910488989226
          powers: {alpha: 1, elevator: 3}
        - coefficient: 1979.9240934764202
          powers: {alpha: 2, elevator: 3}
        - coefficient: -3377.7487562764413
          powers: {alpha: 3, elevator: 3}
        - coefficient: 0.7805604798981173
          powers: {elevator: 2}
        - coefficient: -8.201677420833114
          powers: {alpha: 1, elevator: 2}
        - coefficient: 58.40851569422409
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.36976200331601233
          powers: {beta: 1, elevator: 2}
      - - coefficient: 6.599843860600727
          powers: {elevator: 1}
        - coefficient: -57.20934773040266
          powers: {alpha: 1, elevator: 1}
        - coefficient: 10.249358682007442
          powers: {elevator: 2}
        - coefficient: 2.737225750978215
          powers: {elevator: 3}
        - coefficient: -41.49475515753417
          powers: {alpha: 1, elevator: 2}
        - coefficient: 1.4941075497551148
          powers: {beta: 2, elevator: 1}
        - coefficient: 109.18480942267517
          powers: {elevator: 4}
        - coefficient: -1360.0935005402334
          powers: {alpha: 1, elevator: 4}
        - coefficient: 5528.595547429946
          powers: {alpha: 2, elevator: 4}
        - coefficient: -7422.8949238331015
          powers: {alpha: 3, elevator: 4}
        - coefficient: 105.17252371088009
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -3.7198315732286646
          powers: {elevator: 1}
        - coefficient: 5.550665307482688
          powers: {alpha: 1, elevator: 1}
        - coefficient: 58.985172326289565
          powers: {elevator: 2}
        - coefficient: -4.4024765950061076
          powers: {elevator: 3}
        - coefficient: -288.4206931621587
          powers: {alpha: 1, elevator: 2}
        - coefficient: 367.3116610255719
          powers: {alpha: 2, elevator: 2}
        - coefficient: 1.5788694727615347
          powers: {beta: 2, elevator: 1}
        - coefficient: 15.973583256707961
          powers: {alpha: 1, elevator: 3}
      - - coefficient: -5.454268389263564
          powers: {elevator: 1}
        - coefficient: -56.4556150642693
          powers: {elevator: 2}
        - coefficient: 216.6181877877005
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.5873974126126899
          powers: {elevator: 3}
        - coefficient: 15.080571169080306
          powers: {alpha: 1, elevator: 1}
        - coefficient: -13.54698026241873
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.0953936935706823
          powers: {beta: 2, elevator: 1}
        - coefficient: 8.295612248483776
          powers: {alpha: 1, elevator: 3}
        - coefficient: -205.29735562875308
          powers: {alpha: 2, elevator: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
        elevator: [-0.3490658503988659, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: Cm_aileron
      terms:
      - coefficient: -1.2475699629350652
        powers: {aileron: 2}
      validity:
        aileron: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: Cm_q_hat
      terms:
      - coefficient: -45.289916860951564
        powers: {q_hat: 1}
      - coefficient: -7791.630464454377
        powers: {alpha: 1, q_hat: 2}
      - coefficient: 11625840.74719647
        powers: {alpha: 6, q_hat: 2}
      - coefficient: 5738.025485809979
        powers: {alpha: 3, q_hat: 1}
      - coefficient: 175.13768422246068
        powers: {q_hat: 2}
      - coefficient: -98443.9520594208
        powers: {alpha: 6, q_hat: 1}
      - coefficient: -88442.21959192715
        powers: {alpha: 2, q_hat: 2}
      - coefficient: -8926143.52371426
        powers: {alpha: 5, q_hat: 2}
      - coefficient: 981465.900716805
        powers: {alpha: 3, q_hat: 2}
      - coefficient: 412.54589580968445
        powers: {alpha: 2, q_hat: 1}
      - coefficient: 129548.12575300987
        powers: {alpha: 5, q_hat: 1}
      - coefficient: -53304.33239104981
        powers: {alpha: 4, q_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.005, 0.005]
      scale: 1.0
    Cn:
    - kind: blended
      name: Cn_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: 0.21554441668455765
          powers: {beta: 1}
      - - coefficient: 0.7749191677426416
          powers: {beta: 1}
        - coefficient: 8.124383281184858
          powers: {alpha: 1, beta: 1}
        - coefficient: 46.51791046038376
          powers: {alpha: 2, beta: 1}
      - - coefficient: -16.9331219159116
          powers: {beta: 1}
        - coefficient: 220.82672222849754
          powers: {alpha: 1, beta: 1}
        - coefficient: -1109.7642096764775
          powers: {alpha: 2, beta: 1}
        - coefficient: 1369.5400866991117
          powers: {alpha: 3, beta: 1}
        - coefficient: -7.780417423911519
          powers: {beta: 3}
        - coefficient: 306.35909767768624
          powers: {alpha: 1, beta: 3}
        - coefficient: -2203.6222718311315
          powers: {alpha: 2, beta: 3}
        - coefficient: 14645.907655897241
          powers: {alpha: 3, beta: 3}
      - - coefficient: 33.33268348059223
          powers: {beta: 1}
        - coefficient: -80.35602492066927
          powers: {alpha: 1, beta: 1}
        - coefficient: -477.91933436217596
          powers: {alpha: 2, beta: 1}
        - coefficient: 1426.4339104917408
          powers: {alpha: 3, beta: 1}
        - coefficient: -357.0586983251168
          powers: {beta: 3}
        - coefficient: 650.8046401871821
          powers: {alpha: 1, beta: 3}
        - coefficient: 5132.675834172315
          powers: {alpha: 2, beta: 3}
        - coefficient: -13417.374380397028
          powers: {alpha: 3, beta: 3}
      - - coefficient: -11.20275138118643
          powers: {beta: 1}
        - coefficient: 9.13134920906961
          powers: {alpha: 1, beta: 1}
        - coefficient: 43.900991976427896
          powers: {beta: 3}
        - coefficient: 328.5550599358429
          powers: {alpha: 1, beta: 3}
        - coefficient: -1892.3909688160904
          powers: {alpha: 2, beta: 3}
        - coefficient: 2169.6693211774586
          powers: {alpha: 3, beta: 3}
        - coefficient: 90.44338477235588
          powers: {alpha: 2, beta: 1}
        - coefficient: -128.65559238582063
          powers: {alpha: 3, beta: 1}
      - - coefficient: -5.741220315460922
          powers: {beta: 1}
        - coefficient: 22.145343946726854
          powers: {alpha: 1, beta: 1}
        - coefficient: -21.941545872256413
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.8610893576046448
          powers: {alpha: 3, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: polynomial
      name: Cn_rudder
      terms:
      - coefficient: -0.16995986310820702
        powers: {rudder: 1}
      - coefficient: -0.3998983475403877
        powers: {alpha: 2, rudder: 1}
      - coefficient: -0.35553639338985554
        powers: {beta: 1, rudder: 2}
      - coefficient: 69.381558163344
        powers: {alpha: 6, rudder: 1}
      - coefficient: 28.555083877541197
        powers: {alpha: 4, rudder: 1}
      - coefficient: 0.43632125214744727
        powers: {beta: 2, rudder: 1}
      - coefficient: 6.255422872325995
        powers: {alpha: 4, beta: 1, rudder: 2}
      - coefficient: -2.204285314214212
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -85.6127488176252
        powers: {alpha: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.17453292519943295, 0.17453292519943295]
        rudder: [-0.17453292519943295, 0.17453292519943295]
      scale: 1.0
    - kind: blended
      name: Cn_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: 0.9159096936596038
          powers: {p_hat: 1}
        - coefficient: 8.173046114396158
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 12.052471147362732
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: 1.738221577268352
          powers: {p_hat: 1}
        - coefficient: 78.73856820630287
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 274.0508384410428
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 7571.682646673668
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -0.5949330484606727
          powers: {p_hat: 3}
        - coefficient: -70.0397593013464
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -0.011225275236048958
          powers: {p_hat: 2}
        - coefficient: -0.22366033832399906
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -16.104441122773324
          powers: {alpha: 2, p_hat: 2}
      - - coefficient: -73.60996699720825
          powers: {p_hat: 1}
        - coefficient: 255.58167652401005
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 1701.4728830787358
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -9816.252208183298
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -7.030785509203227
          powers: {p_hat: 3}
        - coefficient: 368.2905306508791
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 78.09289254890537
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 0.46352439076974883
          powers: {p_hat: 2}
      - - coefficient: 67.47840158414718
          powers: {p_hat: 1}
        - coefficient: -42.21427687158514
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -1006.7958580687086
          powers: {p_hat: 3}
        - coefficient: 4783.2248353119585
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 10160.549682198323
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -65939.12520819514
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 5.166348689999631
          powers: {p_hat: 2}
        - coefficient: -151.43011551687357
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 1120.3397327997275
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -915.2577827673326
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 1613.906024806699
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -2853.0419048474614
          powers: {alpha: 3, p_hat: 2}
      - - coefficient: 3002.779064675831
          powers: {p_hat: 3}
        - coefficient: -4761.3908785488675
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -24948.491544420845
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 48016.51089697841
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 168.99694498613897
          powers: {p_hat: 2}
        - coefficient: -459.04762137053774
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -733.7718975714353
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -0.25645984240871794
          powers: {p_hat: 1}
        - coefficient: 2197.4922017584718
          powers: {alpha: 3, p_hat: 2}
      - - coefficient: -1641.7036294787874
          powers: {p_hat: 3}
        - coefficient: 5661.633602904518
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -4854.074929985015
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 1.6644134405563098
          powers: {p_hat: 1}
        - coefficient: -11.633078597292618
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 27.433597483597413
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -21.421954198499787
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -250.79755823208868
          powers: {p_hat: 2}
        - coefficient: 913.6779110777773
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -836.9898757943337
          powers: {alpha: 2, p_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        p_hat: [-0.075, 0.075]
      scale: 1.0
    - kind: blended
      name: Cn_r_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.17453292519943295, 0.2617993877991494, 0.3665191429188092,
        0.5235987755982988]
      width: 0.06108652381980153
      pieces:
      - - coefficient: -0.35766251406281296
          powers: {r_hat: 1}
        - coefficient: 26.37695848344864
          powers: {r_hat: 3}
        - coefficient: -0.36096388485582764
          powers: {r_hat: 2}
        - coefficient: -0.009584518741341658
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.46649412682356445
          powers: {r_hat: 1}
        - coefficient: 20.002376157432796
          powers: {r_hat: 3}
        - coefficient: -0.3872948514487498
          powers: {r_hat: 2}
        - coefficient: -190.5744326078711
          powers: {alpha: 1, r_hat: 3}
      - - coefficient: 2.0494101070462003
          powers: {r_hat: 1}
        - coefficient: 224.20661421796277
          powers: {r_hat: 3}
        - coefficient: -2176.6465858840315
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -0.09262604675639599
          powers: {r_hat: 2}
        - coefficient: 7090.45655766163
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -3.0971044617043293
          powers: {alpha: 1, r_hat: 2}
        - coefficient: -44.5672877367176
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 352.9885183068248
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -738.37597322558
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: -23.18501077773213
          powers: {r_hat: 1}
        - coefficient: -629.7413368876763
          powers: {r_hat: 3}
        - coefficient: 7779.70894547518
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -37893.08295127737
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 66495.50083046933
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 155.69754005503918
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -277.91948404490745
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 3.18325941408692
          powers: {r_hat: 2}
        - coefficient: -17.088288436420104
          powers: {alpha: 1, r_hat: 2}
        - coefficient: 23.235838368108894
          powers: {alpha: 2, r_hat: 2}
      - - coefficient: 3.8842472460531043
          powers: {r_hat: 1}
        - coefficient: -9.670257080681706
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 1253.5038333407954
          powers: {r_hat: 3}
        - coefficient: -13466.457264678711
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 40332.51247668314
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -37111.308907619714
          powers: {alpha: 3, r_hat: 3}
      - - coefficient: 6.560298678071962
          powers: {r_hat: 1}
        - coefficient: -15.120631668014418
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -17.682173656871193
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 41.42045008139442
          powers: {alpha: 3, r_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.075, 0.075]
      scale: 1.0
  min_airspeed: 1.0
gravity: {model: constant, g: 32.174}
atmosphere: {model: us1976}
