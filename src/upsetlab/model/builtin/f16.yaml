# F-16 (Stevens & Lewis data), polynomial aerodynamics identified by MOF, alpha -10..45 deg, beta +-20 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py f16   (about 7 s)
# Identified from the reference table model 'f16-tables' (data in ../shared/data,
# not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward
# selection, fewest terms meeting an error budget per part); parts the stall makes too
# nonlinear for one polynomial are Gaussian-blended in alpha (pieces fitted in alpha-c_i).
# Validity box (rad; rates non-dimensional): alpha [-0.1745, 0.7854], beta [-0.3491, 0.3491], p_hat [-0.1, 0.1], q_hat [-0.05, 0.05], r_hat [-0.1, 0.1], elevator [-0.4363, 0.4363], aileron [-0.3752, 0.3752], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 4.33 %, 110 terms, cond 738  (static:b43, elevator:b60, q_hat:p7)
#   CY: 1.84 %, 37 terms, cond 1282  (static:p1, aileron:p1, rudder:p1, p_hat:p2, r_hat:b32)
#   CZ: 1.22 %, 34 terms, cond 196  (static:p26, elevator:p1, q_hat:p7)
#   Cl: 3.57 %, 211 terms, cond 5626  (static:b66, aileron:b69, rudder:p16, p_hat:p4, r_hat:b56)
#   Cm: 1.70 %, 145 terms, cond 896  (static:b51, elevator:b60, q_hat:b34)
#   Cn: 3.54 %, 232 terms, cond 7719  (static:b75, aileron:p17, rudder:b82, p_hat:b22, r_hat:b36)
# Total 769 terms. Mass, geometry, effectors and engines as in the reference
# model; sign conventions and limits as there (see its provenance).
schema: upsetlab.aircraft/1
name: f16
description: F-16 (Stevens & Lewis data), polynomial aerodynamics identified by MOF
provenance: 'Identified by upsetlab scripts/build_models.py from the reference model ''f16_tables'' (f16_stevens_lewis/stevens_lewis_f16_tables.txt
  (numbers from stanleybak/AeroBenchVVPython, transcribing Stevens & Lewis App. A; data from Nguyen et
  al., NASA TP-1538, 1979). Typos corrected (after Morelli): DAMP CYp at alpha=45 deg: -2.27 -> -0.227;
  DAMP Cmq at alpha=-5 deg: -0.54 -> -5.4. Tables clamp at their edges where the book extrapolates; the
  book''s cg-transfer terms CZ*(xcgr-xcg) and -CY*(xcgr-xcg)*cbar/b are left to the equations of motion.)'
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
      centers: [-0.17453292519943295, 0.08726646259971647, 0.3490658503988659, 0.5585053606381855, 0.7853981633974483]
      width: 0.11999138607461016
      pieces:
      - - coefficient: 5.317359333370331
          powers: {}
        - coefficient: 40.756078435953164
          powers: {alpha: 1}
        - coefficient: 113.80995308019396
          powers: {alpha: 2}
        - coefficient: 113.63979600923513
          powers: {alpha: 3}
      - - coefficient: -2.343440531740854
          powers: {}
        - coefficient: 27.010985778307923
          powers: {alpha: 1}
        - coefficient: -103.4125022256778
          powers: {alpha: 2}
        - coefficient: 295.5719158515829
          powers: {alpha: 3}
        - coefficient: -0.029128347192105355
          powers: {beta: 2}
        - coefficient: -0.29881892413204775
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.9197356655099479
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.2674239950722177
          powers: {beta: 4}
        - coefficient: -2.987186708201434
          powers: {alpha: 1, beta: 4}
        - coefficient: -19.049652068514774
          powers: {alpha: 2, beta: 4}
        - coefficient: -74.07545718998132
          powers: {alpha: 3, beta: 4}
        - coefficient: 1.61747078085834
          powers: {alpha: 3, beta: 2}
      - - coefficient: -4.801493877706057
          powers: {}
        - coefficient: 11.606671659566866
          powers: {alpha: 1}
        - coefficient: 26.98620770632793
          powers: {alpha: 2}
        - coefficient: -92.40267646764113
          powers: {alpha: 3}
        - coefficient: 1.535817954132215
          powers: {beta: 2}
        - coefficient: 14.12128001346627
          powers: {beta: 4}
        - coefficient: -89.74148422790137
          powers: {alpha: 1, beta: 4}
        - coefficient: 201.2479323239964
          powers: {alpha: 2, beta: 4}
        - coefficient: -13.705208090377328
          powers: {alpha: 1, beta: 2}
        - coefficient: 43.23143040141208
          powers: {alpha: 2, beta: 2}
        - coefficient: -195.00160634711506
          powers: {alpha: 3, beta: 4}
        - coefficient: -56.06555695258656
          powers: {alpha: 3, beta: 2}
      - - coefficient: 8.691802086554992
          powers: {}
        - coefficient: -8.005451420515767
          powers: {alpha: 1}
        - coefficient: -23.956171245126882
          powers: {alpha: 2}
        - coefficient: 26.826338460116155
          powers: {alpha: 3}
        - coefficient: 6.4082787781325665
          powers: {beta: 2}
        - coefficient: -19.0417725144449
          powers: {alpha: 1, beta: 2}
        - coefficient: 41.1597651119827
          powers: {beta: 4}
        - coefficient: -159.19445793063122
          powers: {alpha: 1, beta: 4}
        - coefficient: 18.256322537940903
          powers: {alpha: 2, beta: 2}
        - coefficient: -5.4133892048091194
          powers: {alpha: 3, beta: 2}
        - coefficient: 212.1837153652117
          powers: {alpha: 2, beta: 4}
        - coefficient: -96.81001796709634
          powers: {alpha: 3, beta: 4}
      - - coefficient: 4.824041407750637
          powers: {}
        - coefficient: -11.693559683025645
          powers: {alpha: 1}
        - coefficient: 7.212837992303843
          powers: {alpha: 2}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    - kind: blended
      name: CX_elevator
      blend_input: alpha
      centers: [-0.17453292519943295, 0.08726646259971647, 0.3490658503988659, 0.5585053606381855, 0.7853981633974483]
      width: 0.11999138607461016
      pieces:
      - - coefficient: -7.557927975287522
          powers: {elevator: 2}
        - coefficient: 0.5701959228948869
          powers: {elevator: 1}
        - coefficient: 11.752109760033244
          powers: {alpha: 1, elevator: 1}
        - coefficient: 69.48214583979342
          powers: {alpha: 2, elevator: 1}
        - coefficient: 135.0743439696267
          powers: {alpha: 3, elevator: 1}
        - coefficient: -58.504549176913656
          powers: {alpha: 1, elevator: 2}
        - coefficient: -192.80667243435815
          powers: {alpha: 2, elevator: 2}
        - coefficient: -253.6995667454153
          powers: {alpha: 3, elevator: 2}
        - coefficient: 0.9830022309292596
          powers: {elevator: 3}
        - coefficient: 8.555232239167779
          powers: {alpha: 1, elevator: 3}
        - coefficient: 12.281178617448406
          powers: {alpha: 2, elevator: 3}
        - coefficient: -25.846079208520198
          powers: {alpha: 3, elevator: 3}
      - - coefficient: 2.635043847916149
          powers: {elevator: 2}
        - coefficient: -0.3468946366211694
          powers: {elevator: 1}
        - coefficient: -2.0951995106186265
          powers: {alpha: 1, elevator: 1}
        - coefficient: 11.362913816317606
          powers: {alpha: 2, elevator: 1}
        - coefficient: -140.37130670936915
          powers: {alpha: 3, elevator: 1}
        - coefficient: -37.423290941254315
          powers: {alpha: 1, elevator: 2}
        - coefficient: 116.38275927821493
          powers: {alpha: 2, elevator: 2}
        - coefficient: -489.12047586457953
          powers: {alpha: 3, elevator: 2}
        - coefficient: -0.7940357643367998
          powers: {elevator: 3}
        - coefficient: -1.9819319548334544
          powers: {alpha: 1, elevator: 3}
        - coefficient: -36.08800832158529
          powers: {alpha: 2, elevator: 3}
        - coefficient: -275.2908539643289
          powers: {alpha: 3, elevator: 3}
      - - coefficient: 14.26270315899199
          powers: {elevator: 2}
        - coefficient: 4.815916829143346
          powers: {elevator: 1}
        - coefficient: -14.55710448524841
          powers: {alpha: 1, elevator: 1}
        - coefficient: -13.623017758615331
          powers: {alpha: 2, elevator: 1}
        - coefficient: 73.30740330131418
          powers: {alpha: 3, elevator: 1}
        - coefficient: -41.82687838956759
          powers: {alpha: 1, elevator: 2}
        - coefficient: -57.43930031485235
          powers: {alpha: 2, elevator: 2}
        - coefficient: 19.972952634319185
          powers: {elevator: 3}
        - coefficient: -73.67345039874364
          powers: {alpha: 1, elevator: 3}
        - coefficient: 6.169635663404713
          powers: {alpha: 2, elevator: 3}
        - coefficient: 240.141204000549
          powers: {alpha: 3, elevator: 3}
        - coefficient: 265.2576081783174
          powers: {alpha: 3, elevator: 2}
      - - coefficient: -7.510731048680135
          powers: {elevator: 1}
        - coefficient: -27.344141868668007
          powers: {elevator: 2}
        - coefficient: 6.191399840631284
          powers: {alpha: 1, elevator: 1}
        - coefficient: 23.39715852282292
          powers: {alpha: 1, elevator: 2}
        - coefficient: -39.804295303108916
          powers: {elevator: 3}
        - coefficient: 22.30128714617446
          powers: {alpha: 2, elevator: 1}
        - coefficient: 76.37276524290336
          powers: {alpha: 2, elevator: 2}
        - coefficient: 48.745496964120875
          powers: {alpha: 1, elevator: 3}
        - coefficient: -23.596666230818474
          powers: {alpha: 3, elevator: 1}
        - coefficient: 108.33128263445505
          powers: {alpha: 2, elevator: 3}
        - coefficient: -78.30138501232224
          powers: {alpha: 3, elevator: 2}
        - coefficient: -153.0613311235841
          powers: {alpha: 3, elevator: 3}
      - - coefficient: -4.628483361034301
          powers: {elevator: 1}
        - coefficient: -17.030695471183925
          powers: {elevator: 2}
        - coefficient: 20.975436585500496
          powers: {alpha: 1, elevator: 2}
        - coefficient: 12.769801650079135
          powers: {elevator: 3}
        - coefficient: -6.31861755331406
          powers: {alpha: 1, elevator: 3}
        - coefficient: 7.808865029945658
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.8711744496661056
          powers: {alpha: 2, elevator: 1}
        - coefficient: -4.605145590032552
          powers: {alpha: 3, elevator: 1}
        - coefficient: 22.179721811980404
          powers: {alpha: 2, elevator: 2}
        - coefficient: -24.972796121624437
          powers: {alpha: 2, elevator: 3}
        - coefficient: 19.019496648557677
          powers: {alpha: 3, elevator: 3}
        - coefficient: -27.865859722125325
          powers: {alpha: 3, elevator: 2}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        elevator: [-0.4363323129985824, 0.4363323129985824]
      scale: 1.0
    - kind: polynomial
      name: CX_q_hat
      terms:
      - coefficient: 0.36081842852702534
        powers: {q_hat: 1}
      - coefficient: 8.079161339240617
        powers: {alpha: 1, q_hat: 1}
      - coefficient: 33.02766709142162
        powers: {alpha: 2, q_hat: 1}
      - coefficient: -677.654626143444
        powers: {alpha: 6, q_hat: 1}
      - coefficient: -60.74172291583709
        powers: {alpha: 3, q_hat: 1}
      - coefficient: 1091.0195134899907
        powers: {alpha: 5, q_hat: 1}
      - coefficient: -430.0676368223605
        powers: {alpha: 4, q_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        q_hat: [-0.05, 0.05]
      scale: 1.0
    CY:
    - kind: polynomial
      name: CY_static
      terms:
      - coefficient: -1.1459155902616462
        powers: {beta: 1}
      validity:
        beta: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    - kind: polynomial
      name: CY_aileron
      terms:
      - coefficient: 0.06016056848873652
        powers: {aileron: 1}
      validity:
        aileron: [-0.3752457891787809, 0.3752457891787809]
      scale: 1.0
    - kind: polynomial
      name: CY_rudder
      terms:
      - coefficient: 0.16424790127083613
        powers: {rudder: 1}
      validity:
        rudder: [-0.5235987755982988, 0.5235987755982988]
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
      scale: 1.0
    - kind: blended
      name: CY_r_hat
      blend_input: alpha
      centers: [-0.17453292519943295, 0.08726646259971647, 0.3490658503988659, 0.5585053606381855, 0.7853981633974483]
      width: 0.11999138607461016
      pieces:
      - - coefficient: 0.7649518468821577
          powers: {r_hat: 1}
      - - coefficient: 2.71848802676642
          powers: {r_hat: 1}
        - coefficient: 18.885389407090635
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 91.43843550451102
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -94.13272587839971
          powers: {r_hat: 1}
        - coefficient: 746.2366725305012
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -2142.638000753085
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 2042.8003647017124
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: 213.17516452368957
          powers: {r_hat: 1}
        - coefficient: -538.2375085068237
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -440.08562882015076
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 1484.7380847293966
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -1540.5176424791214
          powers: {r_hat: 3}
        - coefficient: 12572.803469706774
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -34439.833572843076
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 32701.110860307213
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -9.435090982883366e-07
          powers: {r_hat: 2}
        - coefficient: 8.150564784533328e-06
          powers: {alpha: 1, r_hat: 2}
        - coefficient: -2.389289118310907e-05
          powers: {alpha: 2, r_hat: 2}
        - coefficient: 2.579597302294745e-05
          powers: {alpha: 3, r_hat: 2}
      - - coefficient: -958.8683584202109
          powers: {r_hat: 1}
        - coefficient: 1289.463452405219
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 711.1904786784199
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -1101.9683453657833
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -8938.357099563156
          powers: {r_hat: 3}
        - coefficient: 1365.0097887413895
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 32537.013344592895
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -26215.27408632937
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -5.464696421003647e-05
          powers: {r_hat: 2}
        - coefficient: 0.00017612900203812747
          powers: {alpha: 1, r_hat: 2}
        - coefficient: -0.00019214117214063327
          powers: {alpha: 2, r_hat: 2}
        - coefficient: 7.079539552947776e-05
          powers: {alpha: 3, r_hat: 2}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        r_hat: [-0.1, 0.1]
      scale: 1.0
    CZ:
    - kind: polynomial
      name: CZ_static
      terms:
      - coefficient: -3.751510864545604
        powers: {alpha: 1}
      - coefficient: 59.12644245994322
        powers: {alpha: 4}
      - coefficient: 3.7509582425782373
        powers: {alpha: 1, beta: 2}
      - coefficient: -0.09897948340932376
        powers: {}
      - coefficient: 2.289528295540192
        powers: {alpha: 2}
      - coefficient: -16.644603651239013
        powers: {alpha: 3}
      - coefficient: -107.51385153401844
        powers: {alpha: 5}
      - coefficient: -59.11773274909679
        powers: {alpha: 4, beta: 2}
      - coefficient: 102.24289130505365
        powers: {alpha: 6}
      - coefficient: -37.371391894073454
        powers: {alpha: 7}
      - coefficient: 0.09896490308724795
        powers: {beta: 2}
      - coefficient: -2.2891910331455527
        powers: {alpha: 2, beta: 2}
      - coefficient: 16.64215179273602
        powers: {alpha: 3, beta: 2}
      - coefficient: 107.49801404056758
        powers: {alpha: 5, beta: 2}
      - coefficient: -102.22783025745012
        powers: {alpha: 6, beta: 2}
      - coefficient: 37.365886842894156
        powers: {alpha: 7, beta: 2}
      - coefficient: -7.153774610072044e-13
        powers: {beta: 4}
      - coefficient: 2.222728526826587e-10
        powers: {alpha: 2, beta: 4}
      - coefficient: -9.943579426366355e-09
        powers: {alpha: 4, beta: 4}
      - coefficient: 6.219199383583242e-10
        powers: {alpha: 3, beta: 4}
      - coefficient: 3.094331078671724e-08
        powers: {alpha: 5, beta: 4}
      - coefficient: -3.856367254571746e-08
        powers: {alpha: 6, beta: 4}
      - coefficient: 1.718679282980765e-08
        powers: {alpha: 7, beta: 4}
      - coefficient: -2.0076821406591644e-11
        powers: {alpha: 1, beta: 4}
      - coefficient: -2.797650366628621e-14
        powers: {alpha: 7, beta: 1}
      - coefficient: 2.0224249654004228e-14
        powers: {alpha: 6, beta: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    - kind: polynomial
      name: CZ_elevator
      terms:
      - coefficient: -0.43544792429942675
        powers: {elevator: 1}
      validity:
        elevator: [-0.4363323129985824, 0.4363323129985824]
      scale: 1.0
    - kind: polynomial
      name: CZ_q_hat
      terms:
      - coefficient: -29.420651756966603
        powers: {q_hat: 1}
      - coefficient: -30.994734435004972
        powers: {alpha: 1, q_hat: 1}
      - coefficient: 223.0509801545627
        powers: {alpha: 2, q_hat: 1}
      - coefficient: -1001.972265006728
        powers: {alpha: 3, q_hat: 1}
      - coefficient: 3044.03357331355
        powers: {alpha: 6, q_hat: 1}
      - coefficient: -5387.024795685442
        powers: {alpha: 5, q_hat: 1}
      - coefficient: 3316.597543474613
        powers: {alpha: 4, q_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        q_hat: [-0.05, 0.05]
      scale: 1.0
    Cl:
    - kind: blended
      name: Cl_static
      blend_input: alpha
      centers: [-0.17453292519943295, 0.0, 0.17453292519943295, 0.3490658503988659, 0.5235987755982988,
        0.6632251157578453, 0.7853981633974483]
      width: 0.07999425738307343
      pieces:
      - - coefficient: -0.12068256508123051
          powers: {beta: 1}
        - coefficient: -0.5633466175880109
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.38816579491817527
          powers: {beta: 3}
        - coefficient: 1.250217790684464
          powers: {alpha: 1, beta: 3}
      - - coefficient: -0.15216509023900826
          powers: {beta: 1}
        - coefficient: -1.1330051772348166
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.4352028008306184
          powers: {beta: 3}
        - coefficient: 2.9430394586245385
          powers: {alpha: 1, beta: 3}
      - - coefficient: 0.4468762855823492
          powers: {beta: 1}
        - coefficient: -9.864467305073267
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.16768310903507583
          powers: {beta: 3}
        - coefficient: 58.95416848933657
          powers: {alpha: 2, beta: 1}
        - coefficient: -159.79848221653606
          powers: {alpha: 3, beta: 1}
        - coefficient: 3.2162059643469623
          powers: {alpha: 1, beta: 3}
        - coefficient: -8.134540424675112
          powers: {beta: 5}
        - coefficient: 104.65247776356782
          powers: {alpha: 1, beta: 5}
        - coefficient: -582.0950039260614
          powers: {alpha: 2, beta: 5}
        - coefficient: -171.54995991072448
          powers: {alpha: 3, beta: 5}
      - - coefficient: 4.841606852482169
          powers: {beta: 1}
        - coefficient: -23.432487346669216
          powers: {alpha: 1, beta: 1}
        - coefficient: 18.5788522888812
          powers: {alpha: 2, beta: 1}
        - coefficient: 28.425285134033494
          powers: {alpha: 3, beta: 1}
        - coefficient: 0.6747672447794737
          powers: {beta: 3}
        - coefficient: 151.37934481872898
          powers: {beta: 5}
        - coefficient: -305.532773290138
          powers: {alpha: 1, beta: 5}
        - coefficient: -2065.916896256649
          powers: {alpha: 2, beta: 5}
        - coefficient: 5207.877961904486
          powers: {alpha: 3, beta: 5}
        - coefficient: 4.688400950365526
          powers: {alpha: 1, beta: 3}
        - coefficient: -52.09399231398366
          powers: {alpha: 2, beta: 3}
        - coefficient: 144.06413267169793
          powers: {alpha: 3, beta: 3}
      - - coefficient: -10.165783544907562
          powers: {beta: 1}
        - coefficient: 13.314816003250591
          powers: {alpha: 1, beta: 1}
        - coefficient: -65.41820154799316
          powers: {beta: 3}
        - coefficient: 115.89603257708865
          powers: {alpha: 1, beta: 3}
        - coefficient: 304.1204308909041
          powers: {alpha: 2, beta: 3}
        - coefficient: -566.8924220565133
          powers: {alpha: 3, beta: 3}
        - coefficient: 63.66962474734315
          powers: {alpha: 2, beta: 1}
        - coefficient: -107.17242941059445
          powers: {alpha: 3, beta: 1}
        - coefficient: -740.8381578569936
          powers: {beta: 5}
        - coefficient: 1957.6186740298795
          powers: {alpha: 1, beta: 5}
        - coefficient: 256.06764556451003
          powers: {alpha: 2, beta: 5}
        - coefficient: -2738.3964328031034
          powers: {alpha: 3, beta: 5}
      - - coefficient: 9.63809834654982
          powers: {beta: 1}
        - coefficient: 13.156883972876546
          powers: {alpha: 1, beta: 1}
        - coefficient: -70.45463270206476
          powers: {alpha: 2, beta: 1}
        - coefficient: 181.99397413159696
          powers: {beta: 5}
        - coefficient: 106.9303385865638
          powers: {beta: 3}
        - coefficient: 12.627763745327217
          powers: {alpha: 1, beta: 5}
        - coefficient: -791.9151741642531
          powers: {alpha: 2, beta: 5}
        - coefficient: -233.39226794098698
          powers: {alpha: 1, beta: 3}
        - coefficient: 110.3988114628653
          powers: {alpha: 2, beta: 3}
        - coefficient: 10.327596403114844
          powers: {alpha: 3, beta: 3}
        - coefficient: 42.97638411064184
          powers: {alpha: 3, beta: 1}
        - coefficient: 541.2131787406358
          powers: {alpha: 3, beta: 5}
      - - coefficient: 30.769240011256663
          powers: {beta: 1}
        - coefficient: -40.53554765971715
          powers: {alpha: 1, beta: 1}
        - coefficient: 1237.3086067195368
          powers: {beta: 5}
        - coefficient: -4668.077673498143
          powers: {alpha: 1, beta: 5}
        - coefficient: 5909.664985284829
          powers: {alpha: 2, beta: 5}
        - coefficient: -50.33563200790343
          powers: {beta: 3}
        - coefficient: 557.8190286820238
          powers: {alpha: 1, beta: 3}
        - coefficient: -1122.961752998901
          powers: {alpha: 2, beta: 3}
        - coefficient: -27.861847214270956
          powers: {alpha: 2, beta: 1}
        - coefficient: 39.10544145929436
          powers: {alpha: 3, beta: 1}
        - coefficient: 635.2122359263752
          powers: {alpha: 3, beta: 3}
        - coefficient: -2501.8667941513004
          powers: {alpha: 3, beta: 5}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    - kind: blended
      name: Cl_aileron
      blend_input: alpha
      centers: [-0.17453292519943295, 0.0, 0.17453292519943295, 0.3490658503988659, 0.5235987755982988,
        0.6632251157578453, 0.7853981633974483]
      width: 0.07999425738307343
      pieces:
      - - coefficient: 0.12335026529580206
          powers: {aileron: 1}
        - coefficient: 1.245529046052863
          powers: {aileron: 1, alpha: 1}
        - coefficient: 1.5062547778204138
          powers: {aileron: 1, alpha: 2}
        - coefficient: 0.05254883837153535
          powers: {aileron: 1, beta: 1}
        - coefficient: 0.38814319196733293
          powers: {aileron: 1, alpha: 1, beta: 1}
      - - coefficient: -0.06281918629120228
          powers: {aileron: 1}
        - coefficient: 2.5340769898809614
          powers: {aileron: 1, alpha: 1}
        - coefficient: 9.413551074967991
          powers: {aileron: 1, alpha: 2}
        - coefficient: 0.029595256350899712
          powers: {aileron: 1, beta: 1}
        - coefficient: 127.5355917715579
          powers: {aileron: 1, alpha: 3}
      - - coefficient: -1.2984319658523167
          powers: {aileron: 1}
        - coefficient: 0.0482177917212429
          powers: {aileron: 1, beta: 1}
        - coefficient: 10.019864822024216
          powers: {aileron: 1, alpha: 1}
        - coefficient: -1.8736114239785167
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 21.289243046110677
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -77.71458538808636
          powers: {aileron: 1, alpha: 3, beta: 1}
        - coefficient: -1.2758004129590839
          powers: {aileron: 1, beta: 3}
        - coefficient: 54.39724077809387
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -511.80649349902495
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: -25.9063515464271
          powers: {aileron: 1, alpha: 2}
        - coefficient: 0.13808531725930367
          powers: {aileron: 1, beta: 2}
        - coefficient: -1.0443284629122525
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: 1.3304196343875858
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: 2421.855680884479
          powers: {aileron: 1, alpha: 3, beta: 3}
      - - coefficient: 2.2571499041042435
          powers: {aileron: 1}
        - coefficient: -12.676643441272168
          powers: {aileron: 1, alpha: 1}
        - coefficient: -219.13122586203883
          powers: {aileron: 1, beta: 3}
        - coefficient: 17.85274576879422
          powers: {aileron: 1, alpha: 2}
        - coefficient: 1235.1656750867987
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: -2001.2821243820208
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 1.929497093245998
          powers: {aileron: 1, beta: 1}
        - coefficient: -0.356291057420979
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 2.000896007480064
          powers: {aileron: 1, beta: 2}
        - coefficient: -12.1804754835448
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: 18.97557248269241
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: -39.46410583276875
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: 76.61275772277678
          powers: {aileron: 1, alpha: 3, beta: 1}
        - coefficient: 629.6956963889514
          powers: {aileron: 1, alpha: 3, beta: 3}
      - - coefficient: -2.930086362869568
          powers: {aileron: 1}
        - coefficient: 5.536199264854961
          powers: {aileron: 1, alpha: 1}
        - coefficient: 44.5125389463543
          powers: {aileron: 1, beta: 3}
        - coefficient: -82.48219174816694
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 9.546859592561898
          powers: {aileron: 1, alpha: 2}
        - coefficient: -19.894498411840125
          powers: {aileron: 1, alpha: 3}
        - coefficient: -3.741171425800008
          powers: {aileron: 1, beta: 2}
        - coefficient: 6.095170076978823
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: 17.852439999601877
          powers: {aileron: 1, alpha: 2, beta: 2}
        - coefficient: -8.688750742587233
          powers: {aileron: 1, beta: 1}
        - coefficient: 29.353895611244404
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: -24.820280594469462
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -31.397612304122436
          powers: {aileron: 1, alpha: 3, beta: 2}
      - - coefficient: 2.6167199220917845
          powers: {aileron: 1}
        - coefficient: -1.2852702571570251
          powers: {aileron: 1, alpha: 1}
        - coefficient: 60.00881634176007
          powers: {aileron: 1, beta: 3}
        - coefficient: -38.892329689619004
          powers: {aileron: 1, alpha: 1, beta: 3}
        - coefficient: 6.4288382785063884
          powers: {aileron: 1, beta: 2}
        - coefficient: -15.13544384357834
          powers: {aileron: 1, alpha: 1, beta: 2}
        - coefficient: -10.498284867838233
          powers: {aileron: 1, alpha: 2}
        - coefficient: 10.220818918682268
          powers: {aileron: 1, alpha: 3}
        - coefficient: -0.43985609688281874
          powers: {aileron: 1, beta: 1}
        - coefficient: -4.423704842162052
          powers: {aileron: 1, alpha: 1, beta: 1}
        - coefficient: 14.147784921474155
          powers: {aileron: 1, alpha: 2, beta: 1}
        - coefficient: -9.754215883334702
          powers: {aileron: 1, alpha: 3, beta: 1}
        - coefficient: -207.19007413463035
          powers: {aileron: 1, alpha: 2, beta: 3}
        - coefficient: 206.29395838836058
          powers: {aileron: 1, alpha: 3, beta: 3}
        - coefficient: 8.813117885533858
          powers: {aileron: 1, alpha: 2, beta: 2}
      - - coefficient: -0.1629117115375089
          powers: {aileron: 1}
        - coefficient: -0.31172111591863333
          powers: {aileron: 1, beta: 3}
        - coefficient: 0.12937670490638575
          powers: {aileron: 1, alpha: 1}
      validity:
        aileron: [-0.3752457891787809, 0.3752457891787809]
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder
      terms:
      - coefficient: 0.02618329976575266
        powers: {rudder: 1}
      - coefficient: -0.015162140023767798
        powers: {alpha: 1, rudder: 1}
      - coefficient: -0.030435717627249077
        powers: {beta: 2, rudder: 1}
      - coefficient: 0.029874602771680168
        powers: {alpha: 2, rudder: 1}
      - coefficient: 162.16630819043309
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 0.2508474668076311
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: -0.43338751482126187
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -34.07777282946814
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: -0.08178183661161414
        powers: {beta: 3, rudder: 1}
      - coefficient: -27.063278775336823
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -288.55593809008695
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: -0.05725307239182398
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.515404858329578
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 43.77993630127436
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -18.382441561847873
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 170.12902900873397
        powers: {alpha: 4, beta: 3, rudder: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
        rudder: [-0.5235987755982988, 0.5235987755982988]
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
      scale: 1.0
    - kind: blended
      name: Cl_r_hat
      blend_input: alpha
      centers: [-0.17453292519943295, 0.0, 0.17453292519943295, 0.3490658503988659, 0.5235987755982988,
        0.6632251157578453, 0.7853981633974483]
      width: 0.07999425738307343
      pieces:
      - - coefficient: -0.8809573323799867
          powers: {r_hat: 1}
        - coefficient: -14.00286730061662
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -86.70854302483318
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -174.81386355117303
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: 0.17290357268069004
          powers: {r_hat: 1}
        - coefficient: 0.22434893243636755
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.18581998385901494
          powers: {r_hat: 1}
        - coefficient: 3.716669574778827
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -21.497418387544876
          powers: {r_hat: 1}
        - coefficient: 191.7695115604236
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -588.6896413886179
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 634.1338452534643
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 24.43905888800636
          powers: {r_hat: 3}
        - coefficient: -430.7830800170461
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 2344.352760705373
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -4256.940441469452
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -2.550607319072097e-07
          powers: {r_hat: 2}
        - coefficient: 3.4990864957275207e-06
          powers: {alpha: 1, r_hat: 2}
        - coefficient: -1.6128952237438185e-05
          powers: {alpha: 2, r_hat: 2}
        - coefficient: 2.604421733087554e-05
          powers: {alpha: 3, r_hat: 2}
      - - coefficient: -10.218693176925633
          powers: {r_hat: 1}
        - coefficient: 14.127605729988513
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -16.919518163392937
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 73.48174159590383
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 1632.9411138777507
          powers: {r_hat: 3}
        - coefficient: -4276.909511205101
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -3210.3267713459627
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 11445.238029451857
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -1.0907331842330811e-05
          powers: {r_hat: 2}
        - coefficient: 3.9722612237786886e-05
          powers: {alpha: 1, r_hat: 2}
        - coefficient: -2.381731267830507e-05
          powers: {alpha: 2, r_hat: 2}
        - coefficient: -3.0518378372611076e-05
          powers: {alpha: 3, r_hat: 2}
      - - coefficient: -15.953908177100963
          powers: {r_hat: 1}
        - coefficient: -171.8484043318975
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 476.26691355033967
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -262.6255342922698
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -3066.425317322955
          powers: {r_hat: 3}
        - coefficient: 2747.2812695354714
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 6326.701823280349
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -4890.009256492907
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 4.785302017604537e-05
          powers: {r_hat: 2}
        - coefficient: -0.00010401100140452876
          powers: {alpha: 1, r_hat: 2}
        - coefficient: -7.695466125958722e-06
          powers: {alpha: 2, r_hat: 2}
        - coefficient: 9.23197971206444e-05
          powers: {alpha: 3, r_hat: 2}
      - - coefficient: -288.3095944595472
          powers: {r_hat: 1}
        - coefficient: 765.262424428968
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -654.4642318128015
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 176.63765478983234
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -8817.735042135691
          powers: {r_hat: 3}
        - coefficient: 8364.390867477627
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 17197.787542651073
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -17677.971921218184
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -6.777377800349464e-05
          powers: {r_hat: 2}
        - coefficient: 0.000170052488309897
          powers: {alpha: 1, r_hat: 2}
        - coefficient: -0.00013563371421885942
          powers: {alpha: 2, r_hat: 2}
        - coefficient: 3.304957538020911e-05
          powers: {alpha: 3, r_hat: 2}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        r_hat: [-0.1, 0.1]
      scale: 1.0
    Cm:
    - kind: blended
      name: Cm_static
      blend_input: alpha
      centers: [-0.17453292519943295, 0.08726646259971647, 0.3490658503988659, 0.5585053606381855, 0.7853981633974483]
      width: 0.11999138607461016
      pieces:
      - - coefficient: 1.5601812041958705
          powers: {}
        - coefficient: 10.309965111382441
          powers: {alpha: 1}
        - coefficient: 18.374969602777792
          powers: {alpha: 2}
      - - coefficient: -0.6801516359460361
          powers: {}
        - coefficient: 8.977884203180624
          powers: {alpha: 1}
        - coefficient: -37.74301614353092
          powers: {alpha: 2}
        - coefficient: 113.45397792605904
          powers: {alpha: 3}
        - coefficient: -0.10393701359996772
          powers: {beta: 2}
        - coefficient: -0.8436463306861527
          powers: {alpha: 1, beta: 2}
        - coefficient: -2.1754138009107233
          powers: {beta: 4}
        - coefficient: -22.074973438597887
          powers: {alpha: 1, beta: 4}
        - coefficient: -1.2377244911731768
          powers: {alpha: 2, beta: 2}
        - coefficient: 7.982738219737007
          powers: {alpha: 3, beta: 2}
        - coefficient: -95.36811596531375
          powers: {alpha: 2, beta: 4}
        - coefficient: -177.3823584162099
          powers: {alpha: 3, beta: 4}
      - - coefficient: -2.1195908124841094
          powers: {}
        - coefficient: 6.8485124175945975
          powers: {alpha: 1}
        - coefficient: 3.0665330257210184
          powers: {alpha: 2}
        - coefficient: -33.47962528183963
          powers: {alpha: 3}
        - coefficient: 5.375930881000518
          powers: {beta: 2}
        - coefficient: 114.52534062994683
          powers: {beta: 4}
        - coefficient: -57.60487790049401
          powers: {alpha: 1, beta: 2}
        - coefficient: 214.03827741530384
          powers: {alpha: 2, beta: 2}
        - coefficient: -936.6725707332643
          powers: {alpha: 1, beta: 4}
        - coefficient: 2841.5079187784017
          powers: {alpha: 2, beta: 4}
        - coefficient: -370.93047980974484
          powers: {alpha: 3, beta: 2}
        - coefficient: -3812.0811977540525
          powers: {alpha: 3, beta: 4}
      - - coefficient: 6.260750289143935
          powers: {}
        - coefficient: -6.840203366857429
          powers: {alpha: 1}
        - coefficient: -22.725283385883746
          powers: {alpha: 2}
        - coefficient: 32.74963558504174
          powers: {alpha: 3}
        - coefficient: 55.55940608683901
          powers: {beta: 2}
        - coefficient: -69.42714038611308
          powers: {alpha: 1, beta: 2}
        - coefficient: -188.3659938901993
          powers: {alpha: 2, beta: 2}
        - coefficient: 287.6613612731319
          powers: {alpha: 3, beta: 2}
        - coefficient: 360.0493042611802
          powers: {beta: 4}
        - coefficient: -392.65328735595176
          powers: {alpha: 1, beta: 4}
        - coefficient: -1284.661651119151
          powers: {alpha: 2, beta: 4}
        - coefficient: 1809.218840767832
          powers: {alpha: 3, beta: 4}
      - - coefficient: -10.258759614174478
          powers: {}
        - coefficient: 16.359182602912785
          powers: {alpha: 1}
        - coefficient: 0.669421045969507
          powers: {alpha: 2}
        - coefficient: -7.03240784881768
          powers: {alpha: 3}
        - coefficient: -258.4932834710997
          powers: {beta: 4}
        - coefficient: 52.219893919031946
          powers: {alpha: 1, beta: 4}
        - coefficient: 797.7921062355546
          powers: {alpha: 2, beta: 4}
        - coefficient: -611.8184886831876
          powers: {alpha: 3, beta: 4}
        - coefficient: -53.44811536874997
          powers: {beta: 2}
        - coefficient: 22.6180353927957
          powers: {alpha: 1, beta: 2}
        - coefficient: 142.51897638952298
          powers: {alpha: 2, beta: 2}
        - coefficient: -115.93418268014081
          powers: {alpha: 3, beta: 2}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    - kind: blended
      name: Cm_elevator
      blend_input: alpha
      centers: [-0.17453292519943295, 0.08726646259971647, 0.3490658503988659, 0.5585053606381855, 0.7853981633974483]
      width: 0.11999138607461016
      pieces:
      - - coefficient: -9.856846074646361
          powers: {elevator: 1}
        - coefficient: 45.01719408352147
          powers: {elevator: 3}
        - coefficient: 64.16208298785355
          powers: {elevator: 2}
        - coefficient: 326.1530871032714
          powers: {alpha: 1, elevator: 3}
        - coefficient: 813.3993671081562
          powers: {alpha: 2, elevator: 3}
        - coefficient: 606.4699989616308
          powers: {alpha: 3, elevator: 3}
        - coefficient: -91.58848741113475
          powers: {alpha: 1, elevator: 1}
        - coefficient: -356.0595399719856
          powers: {alpha: 2, elevator: 1}
        - coefficient: -529.5676160972274
          powers: {alpha: 3, elevator: 1}
        - coefficient: 572.6563493417341
          powers: {alpha: 1, elevator: 2}
        - coefficient: 2014.078735997826
          powers: {alpha: 2, elevator: 2}
        - coefficient: 2774.308760838964
          powers: {alpha: 3, elevator: 2}
      - - coefficient: 3.8210954644847335
          powers: {elevator: 1}
        - coefficient: -28.98359975254034
          powers: {elevator: 2}
        - coefficient: 269.2260618975337
          powers: {alpha: 1, elevator: 2}
        - coefficient: -1002.579430829262
          powers: {alpha: 2, elevator: 2}
        - coefficient: -19.25839881312498
          powers: {elevator: 3}
        - coefficient: 220.52812930695276
          powers: {alpha: 1, elevator: 3}
        - coefficient: -986.2953183104821
          powers: {alpha: 2, elevator: 3}
        - coefficient: -32.956984222252785
          powers: {alpha: 1, elevator: 1}
        - coefficient: 123.43907251703294
          powers: {alpha: 2, elevator: 1}
        - coefficient: 14.197611123085956
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1750.3690829847596
          powers: {alpha: 3, elevator: 2}
        - coefficient: 2110.5932473693674
          powers: {alpha: 3, elevator: 3}
      - - coefficient: -9.457300664071163
          powers: {elevator: 1}
        - coefficient: 1.736079094662521
          powers: {elevator: 2}
        - coefficient: -55.89568082517339
          powers: {alpha: 1, elevator: 2}
        - coefficient: -5.311359230691846
          powers: {elevator: 3}
        - coefficient: 27.00957197211538
          powers: {alpha: 1, elevator: 1}
        - coefficient: 29.910328408629837
          powers: {alpha: 2, elevator: 1}
        - coefficient: -150.72225292527088
          powers: {alpha: 3, elevator: 1}
        - coefficient: 223.50269280558226
          powers: {alpha: 2, elevator: 2}
        - coefficient: -229.9958188547809
          powers: {alpha: 3, elevator: 2}
        - coefficient: -3.6169508201706306
          powers: {alpha: 1, elevator: 3}
        - coefficient: 60.01513224276439
          powers: {alpha: 2, elevator: 3}
        - coefficient: -98.74596104178006
          powers: {alpha: 3, elevator: 3}
      - - coefficient: 13.266421722919912
          powers: {elevator: 1}
        - coefficient: -24.162585607228795
          powers: {elevator: 2}
        - coefficient: -12.08339747769946
          powers: {alpha: 1, elevator: 1}
        - coefficient: 42.023515638469995
          powers: {alpha: 1, elevator: 2}
        - coefficient: 19.80667112593252
          powers: {elevator: 3}
        - coefficient: -36.22530294906272
          powers: {alpha: 1, elevator: 3}
        - coefficient: -19.675155026587984
          powers: {alpha: 2, elevator: 3}
        - coefficient: -37.098087592155366
          powers: {alpha: 2, elevator: 1}
        - coefficient: 111.69648441700257
          powers: {alpha: 2, elevator: 2}
        - coefficient: -216.47850087777908
          powers: {alpha: 3, elevator: 2}
        - coefficient: 48.455184065886314
          powers: {alpha: 3, elevator: 3}
        - coefficient: 38.03560950770997
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 8.34992314773898
          powers: {elevator: 1}
        - coefficient: 98.9286930416707
          powers: {elevator: 2}
        - coefficient: -13.26789381006829
          powers: {alpha: 1, elevator: 1}
        - coefficient: 15.051036972281516
          powers: {elevator: 3}
        - coefficient: -40.451750682950376
          powers: {alpha: 1, elevator: 3}
        - coefficient: -110.23104075883631
          powers: {alpha: 1, elevator: 2}
        - coefficient: -120.36449235034681
          powers: {alpha: 2, elevator: 2}
        - coefficient: 138.00511378617708
          powers: {alpha: 3, elevator: 2}
        - coefficient: -6.501878452254789
          powers: {alpha: 2, elevator: 1}
        - coefficient: 12.329898458114465
          powers: {alpha: 3, elevator: 1}
        - coefficient: 32.749741506640426
          powers: {alpha: 2, elevator: 3}
        - coefficient: -7.944339364577011
          powers: {alpha: 3, elevator: 3}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        elevator: [-0.4363323129985824, 0.4363323129985824]
      scale: 1.0
    - kind: blended
      name: Cm_q_hat
      blend_input: alpha
      centers: [-0.17453292519943295, 0.08726646259971647, 0.3490658503988659, 0.5585053606381855, 0.7853981633974483]
      width: 0.11999138607461016
      pieces:
      - - coefficient: 163.79652125986598
          powers: {q_hat: 1}
        - coefficient: 1077.4239973645795
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 1896.1255116128302
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -75.08727949249312
          powers: {q_hat: 1}
        - coefficient: 1002.940154464187
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -3934.0686053269255
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 14428.918891082458
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 30.926132493874935
          powers: {q_hat: 3}
        - coefficient: 341.9343015011697
          powers: {alpha: 1, q_hat: 3}
        - coefficient: 2453.264616874296
          powers: {alpha: 2, q_hat: 3}
        - coefficient: 11806.972039396594
          powers: {alpha: 3, q_hat: 3}
        - coefficient: -1.6560089316967362e-09
          powers: {q_hat: 2}
        - coefficient: -1.8494812016960505e-08
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -1.323635179428819e-07
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -6.118943779980425e-07
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -356.1839069352216
          powers: {q_hat: 1}
        - coefficient: 1142.0669439126848
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 302.8910639060693
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -3989.667595759385
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -1627.7242800473236
          powers: {q_hat: 3}
        - coefficient: 9208.444544434178
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -17805.29460933723
          powers: {alpha: 2, q_hat: 3}
        - coefficient: 11661.224978165485
          powers: {alpha: 3, q_hat: 3}
        - coefficient: 8.750186695941516e-08
          powers: {q_hat: 2}
        - coefficient: -4.976414895065245e-07
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 9.675726036567325e-07
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -6.37251444303222e-07
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 480.1633447745921
          powers: {q_hat: 1}
        - coefficient: -512.9228996164509
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -1417.0233530927023
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 1818.059239958535
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -181.0468421095426
          powers: {q_hat: 1}
        - coefficient: 306.65838629450536
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -128.4002852516656
          powers: {alpha: 2, q_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        q_hat: [-0.05, 0.05]
      scale: 1.0
    Cn:
    - kind: blended
      name: Cn_static
      blend_input: alpha
      centers: [-0.17453292519943295, 0.0, 0.17453292519943295, 0.3490658503988659, 0.5235987755982988,
        0.6632251157578453, 0.7853981633974483]
      width: 0.07999425738307343
      pieces:
      - - coefficient: 0.2070539304974251
          powers: {beta: 1}
        - coefficient: 3.724012385738367
          powers: {beta: 3}
        - coefficient: 31.54223995513677
          powers: {alpha: 1, beta: 3}
        - coefficient: 67.81608181953324
          powers: {alpha: 2, beta: 3}
      - - coefficient: 0.020731291231134766
          powers: {beta: 1}
        - coefficient: 42.144370231006455
          powers: {beta: 5}
        - coefficient: 803.0736707831201
          powers: {alpha: 1, beta: 5}
        - coefficient: 7982.495260453634
          powers: {alpha: 2, beta: 5}
        - coefficient: -2.518249551284479
          powers: {beta: 3}
        - coefficient: -41.2591575007822
          powers: {alpha: 1, beta: 3}
        - coefficient: -699.3585184932186
          powers: {alpha: 2, beta: 3}
        - coefficient: -2918.0599091474805
          powers: {alpha: 3, beta: 3}
        - coefficient: -2.802300351924526
          powers: {alpha: 1, beta: 1}
        - coefficient: -7.817805603915705
          powers: {alpha: 2, beta: 1}
        - coefficient: 34737.735884487905
          powers: {alpha: 3, beta: 5}
      - - coefficient: 2.48070281181871
          powers: {beta: 1}
        - coefficient: 25.061826806144147
          powers: {beta: 3}
        - coefficient: -132.3655512167136
          powers: {alpha: 1, beta: 3}
        - coefficient: -200.55495409271415
          powers: {alpha: 2, beta: 3}
        - coefficient: -32.77223029883861
          powers: {alpha: 1, beta: 1}
        - coefficient: 179.07173671569876
          powers: {alpha: 2, beta: 1}
        - coefficient: -407.771556453661
          powers: {alpha: 3, beta: 1}
        - coefficient: -480.051658639495
          powers: {beta: 5}
        - coefficient: 4127.752165729478
          powers: {alpha: 1, beta: 5}
        - coefficient: -10606.624921960078
          powers: {alpha: 2, beta: 5}
        - coefficient: 2247.689201161284
          powers: {alpha: 3, beta: 5}
        - coefficient: 1762.5788452377958
          powers: {alpha: 3, beta: 3}
      - - coefficient: 6.878397100760801
          powers: {beta: 1}
        - coefficient: -15.718550762853186
          powers: {alpha: 1, beta: 1}
        - coefficient: -21.710263032072692
          powers: {beta: 3}
        - coefficient: 50.227671312631145
          powers: {alpha: 1, beta: 3}
        - coefficient: 29.369075142354976
          powers: {alpha: 2, beta: 3}
        - coefficient: -38.49018604049673
          powers: {alpha: 3, beta: 3}
        - coefficient: -54.05543360091881
          powers: {alpha: 2, beta: 1}
        - coefficient: 327.9606482500521
          powers: {beta: 5}
        - coefficient: -918.4594719545121
          powers: {alpha: 1, beta: 5}
        - coefficient: -1713.2472532284348
          powers: {alpha: 2, beta: 5}
        - coefficient: 144.24693577100004
          powers: {alpha: 3, beta: 1}
        - coefficient: 5510.468596379827
          powers: {alpha: 3, beta: 5}
      - - coefficient: -15.11180309657948
          powers: {beta: 1}
        - coefficient: 30.38478625929194
          powers: {alpha: 1, beta: 1}
        - coefficient: 34.67498373320842
          powers: {alpha: 2, beta: 1}
        - coefficient: -525.9548621318737
          powers: {beta: 5}
        - coefficient: 955.2670322079736
          powers: {alpha: 1, beta: 5}
        - coefficient: 1633.4851495473226
          powers: {alpha: 2, beta: 5}
        - coefficient: -3050.22225239835
          powers: {alpha: 3, beta: 5}
        - coefficient: -74.76243007156032
          powers: {beta: 3}
        - coefficient: -73.27619750134888
          powers: {alpha: 3, beta: 1}
        - coefficient: 63.39004317763393
          powers: {alpha: 1, beta: 3}
        - coefficient: 677.2241762731899
          powers: {alpha: 2, beta: 3}
        - coefficient: -1064.0836429000021
          powers: {alpha: 3, beta: 3}
      - - coefficient: -2.8162704076456966
          powers: {beta: 1}
        - coefficient: -15.485185825014408
          powers: {alpha: 1, beta: 1}
        - coefficient: -156.80258126764008
          powers: {beta: 3}
        - coefficient: 981.7901448449398
          powers: {alpha: 1, beta: 3}
        - coefficient: -1429.402556655153
          powers: {alpha: 2, beta: 3}
        - coefficient: 753.6891421075718
          powers: {beta: 5}
        - coefficient: -3101.618053967975
          powers: {alpha: 1, beta: 5}
        - coefficient: 4748.437935543478
          powers: {alpha: 2, beta: 5}
        - coefficient: -2720.013711274607
          powers: {alpha: 3, beta: 5}
        - coefficient: 65.8421058166142
          powers: {alpha: 2, beta: 1}
        - coefficient: 439.86946258748395
          powers: {alpha: 3, beta: 3}
        - coefficient: -54.41648628453772
          powers: {alpha: 3, beta: 1}
      - - coefficient: -19.134651431725935
          powers: {beta: 1}
        - coefficient: -778.4642930221281
          powers: {beta: 5}
        - coefficient: 71.30486311101512
          powers: {alpha: 1, beta: 1}
        - coefficient: -88.81094468407473
          powers: {alpha: 2, beta: 1}
        - coefficient: 36.49922656245468
          powers: {alpha: 3, beta: 1}
        - coefficient: 799.133041899566
          powers: {beta: 3}
        - coefficient: -2592.624512069486
          powers: {alpha: 1, beta: 3}
        - coefficient: 3046.853362260491
          powers: {alpha: 2, beta: 3}
        - coefficient: -1287.2613841810823
          powers: {alpha: 3, beta: 3}
        - coefficient: 8280.782684081529
          powers: {alpha: 1, beta: 5}
        - coefficient: -16686.052384578565
          powers: {alpha: 2, beta: 5}
        - coefficient: 9502.196148199377
          powers: {alpha: 3, beta: 5}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    - kind: polynomial
      name: Cn_aileron
      terms:
      - coefficient: -0.014816989298536433
        powers: {beta: 2, aileron: 1}
      - coefficient: -0.027651606426661268
        powers: {aileron: 1}
      - coefficient: 4.938141412295983
        powers: {alpha: 4, aileron: 1}
      - coefficient: 0.8325160749250088
        powers: {beta: 3, aileron: 1}
      - coefficient: 131.6438270319577
        powers: {alpha: 3, beta: 3, aileron: 1}
      - coefficient: -1.1994270362255919
        powers: {alpha: 1, beta: 3, aileron: 1}
      - coefficient: 1217.0931763775368
        powers: {alpha: 5, beta: 3, aileron: 1}
      - coefficient: 6.737151132806422
        powers: {alpha: 6, aileron: 1}
      - coefficient: 0.17396371407769118
        powers: {alpha: 4, beta: 2, aileron: 1}
      - coefficient: -0.06297106480124962
        powers: {beta: 1, aileron: 1}
      - coefficient: 0.15061920614431562
        powers: {alpha: 1, beta: 1, aileron: 1}
      - coefficient: 6.6125325227284355
        powers: {alpha: 2, beta: 3, aileron: 1}
      - coefficient: -11.203823324409026
        powers: {alpha: 5, aileron: 1}
      - coefficient: 0.030255241538247178
        powers: {alpha: 1, aileron: 1}
      - coefficient: -0.13612532091494767
        powers: {alpha: 2, aileron: 1}
      - coefficient: -749.1109507732166
        powers: {alpha: 4, beta: 3, aileron: 1}
      - coefficient: -627.1506929591503
        powers: {alpha: 6, beta: 3, aileron: 1}
      validity:
        aileron: [-0.3752457891787809, 0.3752457891787809]
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    - kind: blended
      name: Cn_rudder
      blend_input: alpha
      centers: [-0.17453292519943295, 0.0, 0.17453292519943295, 0.3490658503988659, 0.5235987755982988,
        0.6632251157578453, 0.7853981633974483]
      width: 0.07999425738307343
      pieces:
      - - coefficient: -0.08322185469945073
          powers: {rudder: 1}
        - coefficient: -52.90989682251827
          powers: {beta: 3, rudder: 1}
        - coefficient: -370.17972124047554
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.028116031786591417
          powers: {beta: 1, rudder: 1}
        - coefficient: -705.8973908226163
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.06646884021727456
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.08759882239605496
          powers: {rudder: 1}
        - coefficient: -4.424922089231182
          powers: {beta: 3, rudder: 1}
        - coefficient: -278.4008559072081
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -459.17740144146165
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -13460.992591081396
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 0.04845718275069001
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.021458502170724342
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.00793294676619477
          powers: {rudder: 1}
        - coefficient: 104.91346291068916
          powers: {beta: 3, rudder: 1}
        - coefficient: -939.3308211401408
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.030770788620627088
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.702823357621644
          powers: {alpha: 1, rudder: 1}
        - coefficient: 2819.277699037889
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.04039561329580904
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.7045764542981834
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 12.721939290832202
          powers: {alpha: 2, rudder: 1}
        - coefficient: -2132.354106350303
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -43.50396366984223
          powers: {alpha: 3, rudder: 1}
        - coefficient: 4.586662081533637
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: 2.670170973498002
          powers: {rudder: 1}
        - coefficient: -71.42617432585881
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.2161739731794636
          powers: {beta: 2, rudder: 1}
        - coefficient: -7.676401870918395
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 13.15259712002007
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -2.4417687076331647
          powers: {beta: 1, rudder: 1}
        - coefficient: 14.096773282808943
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -20.98095096454145
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -16.247756703392234
          powers: {alpha: 1, rudder: 1}
        - coefficient: 30.078546268565386
          powers: {alpha: 2, rudder: 1}
        - coefficient: -14.952851326565913
          powers: {alpha: 3, rudder: 1}
        - coefficient: 278.7985178978919
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 70.31287569723251
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -940.3208242795844
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: -2.4001489383556294
          powers: {rudder: 1}
        - coefficient: 8.555691360148261
          powers: {alpha: 1, rudder: 1}
        - coefficient: 183.52278351085693
          powers: {beta: 3, rudder: 1}
        - coefficient: 3.0030962222507354
          powers: {beta: 2, rudder: 1}
        - coefficient: -324.36726115361216
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -39.12478430593382
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 3.5080482310943615
          powers: {beta: 1, rudder: 1}
        - coefficient: -11.935142399739457
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 10.008574716792946
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -8.090310744038305
          powers: {alpha: 2, rudder: 1}
        - coefficient: 110.51885248909397
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -726.6673431190796
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 1367.121471665318
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -83.72960016449083
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 0.13510451354921196
          powers: {rudder: 1}
        - coefficient: 0.3767464616784901
          powers: {alpha: 1, rudder: 1}
        - coefficient: -36.428442625047595
          powers: {beta: 2, rudder: 1}
        - coefficient: 14.314173538131486
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.0099749002611105
          powers: {alpha: 2, rudder: 1}
        - coefficient: 81.0374415718059
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -2.0628088681773886
          powers: {beta: 1, rudder: 1}
        - coefficient: 15.483375650856516
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -35.14980501133207
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -343.77622172389846
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 595.8311948830733
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -166.49008189339713
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 10.095985755041033
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -77.56487199003304
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 25.64344100484627
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 1.8589579452963183
          powers: {rudder: 1}
        - coefficient: -4.9115939965901845
          powers: {alpha: 1, rudder: 1}
        - coefficient: -352.78609753930687
          powers: {beta: 3, rudder: 1}
        - coefficient: 856.2801497245026
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 10.987686499035291
          powers: {beta: 2, rudder: 1}
        - coefficient: -12.25622815316434
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -2.6101939599397244
          powers: {beta: 1, rudder: 1}
        - coefficient: -13.326418915593068
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 41.79219735743582
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -26.69558670855136
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 4.061145973856907
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.9857862281003562
          powers: {alpha: 3, rudder: 1}
        - coefficient: -660.3614758906343
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 158.43244348856
          powers: {alpha: 3, beta: 3, rudder: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        beta: [-0.3490658503988659, 0.3490658503988659]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    - kind: blended
      name: Cn_p_hat
      blend_input: alpha
      centers: [-0.17453292519943295, 0.0, 0.17453292519943295, 0.3490658503988659, 0.5235987755982988,
        0.6632251157578453, 0.7853981633974483]
      width: 0.07999425738307343
      pieces:
      - - coefficient: 0.06838974315428026
          powers: {p_hat: 1}
      - - coefficient: 0.10272616608417548
          powers: {p_hat: 1}
        - coefficient: 0.6375417359699418
          powers: {alpha: 1, p_hat: 1}
      - - coefficient: -0.5735563630049646
          powers: {p_hat: 1}
        - coefficient: 6.042703867471493
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -17.26078546595071
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: 0.07367657481070426
          powers: {p_hat: 1}
        - coefficient: -0.7527859929880345
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 11.177374847750928
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -30.8859358173134
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: 13.842659830472394
          powers: {p_hat: 1}
        - coefficient: -20.888201309282806
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -80.2906868475881
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 141.24272954798647
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -2.0966537760180453
          powers: {p_hat: 1}
        - coefficient: -37.728052025469665
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 80.9689963194005
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -27.683139307338113
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -53.035165806828196
          powers: {p_hat: 1}
        - coefficient: 115.79919149266311
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -66.27331164539697
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 3.2902463897231606
          powers: {alpha: 3, p_hat: 1}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        p_hat: [-0.1, 0.1]
      scale: 1.0
    - kind: blended
      name: Cn_r_hat
      blend_input: alpha
      centers: [-0.17453292519943295, 0.0, 0.17453292519943295, 0.3490658503988659, 0.5235987755982988,
        0.6632251157578453, 0.7853981633974483]
      width: 0.07999425738307343
      pieces:
      - - coefficient: -0.3785027064963475
          powers: {r_hat: 1}
      - - coefficient: -0.3498192979825357
          powers: {r_hat: 1}
      - - coefficient: -0.6608714628493588
          powers: {r_hat: 1}
        - coefficient: 4.071182423692665
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -18.380568170861697
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 5.5196166329538885
          powers: {r_hat: 1}
        - coefficient: -35.549634626755626
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 55.332267801290755
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -14.584403653812052
          powers: {r_hat: 1}
        - coefficient: 0.25977446429582923
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 170.30291994385735
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -238.82054102755018
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: -32.64890536095821
          powers: {r_hat: 1}
        - coefficient: 173.21855230539734
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -205.2679822088317
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 17.61564106285918
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 139.91748870197125
          powers: {r_hat: 3}
        - coefficient: -1578.4858531253317
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 4685.316885625289
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -4275.653655132376
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -2.0661356245639694e-06
          powers: {r_hat: 2}
        - coefficient: 1.189061313206954e-05
          powers: {alpha: 1, r_hat: 2}
        - coefficient: -2.29645495892065e-05
          powers: {alpha: 2, r_hat: 2}
        - coefficient: 1.4882868058003287e-05
          powers: {alpha: 3, r_hat: 2}
      - - coefficient: 151.8412323435767
          powers: {r_hat: 1}
        - coefficient: -381.86068548962066
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 315.5183677938849
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -88.72100655866763
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 2557.5953167755183
          powers: {r_hat: 3}
        - coefficient: -1865.7262668384874
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -6083.856550768595
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 5673.501531541907
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 1.2661333301139964e-05
          powers: {r_hat: 2}
        - coefficient: -5.334986779030592e-05
          powers: {alpha: 1, r_hat: 2}
        - coefficient: 7.279313705443435e-05
          powers: {alpha: 2, r_hat: 2}
        - coefficient: -3.253434740132227e-05
          powers: {alpha: 3, r_hat: 2}
      validity:
        alpha: [-0.17453292519943295, 0.7853981633974483]
        r_hat: [-0.1, 0.1]
      scale: 1.0
  min_airspeed: 1.0
gravity: {model: constant, g: 32.17}
atmosphere: {model: stevens-lewis}
