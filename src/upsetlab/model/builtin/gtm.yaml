# NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF, alpha -5..85 deg, beta +-45 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py gtm   (about 11 s)
# Identified from the reference table model 'gtm-tables' (data in ../shared/data,
# not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward
# selection, fewest terms meeting an error budget per part); parts the stall makes too
# nonlinear for one polynomial are Gaussian-blended in alpha (pieces fitted in alpha-c_i).
# Increments of elevator, aileron, rudder: one part per table breakpoint (label
# surface+-deg): a function of (alpha, beta) times the deflection held to 0..it
# (aileron, rudder: the tables are mirror-symmetric; the positive corner is fitted,
# the negative one is its mirror image, label surface+-deg).
# Plan: budget 2.5 % per part (ramp corners 1.8 %, caps 10 terms per piece),
#   budgets (%): CX.static 0.8, CZ.static 0.3, Cm.static 0.25, CY.static 1, Cl.static 1, Cn.static
#   1, CX.q_hat 1, CZ.q_hat 1, Cm.q_hat 1, Cm.elevator-10 0.6, Cm.elevator+10 0.6, CZ.elevator-10
#   0.5, CZ.elevator+10 0.6, Cm.aileron+-10 1.2, CX.elevator 3, CZ.elevator 1, Cm.elevator 1.2,
#   CX.aileron 4.5, CX.rudder 4.5, CY.aileron 4, CY.rudder 4, CZ.aileron 3, CZ.rudder 3,
#   Cl.aileron 3.5, Cl.rudder 3.5, Cm.aileron 3, Cm.rudder 3, Cn.aileron 3.5, Cn.rudder 3.5; piece
#   caps: Cn.aileron 12, Cn.rudder 12, CY.rudder 12
# Validity box (rad; rates non-dimensional): alpha [-0.08727, 1.484], beta [-0.7854, 0.7854], p_hat [-0.107, 0.107], q_hat [-0.0075, 0.0075], r_hat [-0.112, 0.112], elevator [-0.5236, 0.3491], aileron [-0.3491, 0.3491], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 7.16 %, 794 terms, cond 87173  (static:b158, elevator-30:b86, elevator-20:b82, elevator-10:b43, elevator+10:b19, elevator+20:p5, aileron+-10:b98, aileron+-20:b88, rudder+-10:b62, rudder+-30:b63, q_hat:b90)
#   CY: 4.43 %, 426 terms, cond 159441  (static:b42, aileron+-10:b106, aileron+-20:b106, rudder+-10:b82, rudder+-30:p37, p_hat:b39, r_hat:p14)
#   CZ: 1.83 %, 537 terms, cond 8137  (static:b111, elevator-30:b74, elevator-20:p19, elevator-10:p22, elevator+10:p30, elevator+20:p9, aileron+-10:b63, aileron+-20:b69, rudder+-10:b61, rudder+-30:b40, q_hat:b39)
#   Cl: 5.47 %, 530 terms, cond 16097  (static:b79, aileron+-10:b112, aileron+-20:b176, rudder+-10:p22, rudder+-30:p26, p_hat:b65, r_hat:b50)
#   Cm: 3.54 %, 1197 terms, cond 24251  (static:b153, elevator-30:b124, elevator-20:b128, elevator-10:b115, elevator+10:b128, elevator+20:b114, aileron+-10:b214, aileron+-20:b129, rudder+-10:p25, rudder+-30:p27, q_hat:b40)
#   Cn: 6.40 %, 729 terms, cond 453575  (static:b118, aileron+-10:b130, aileron+-20:b147, rudder+-10:b102, rudder+-30:b120, p_hat:b52, r_hat:b60)
# Damage increments (fraction parameter damage.<name>), identified over alpha -5..30 deg, beta +-15 deg (inputs held there); rms error of each
# case's total increment there, % of the rms coefficient (its share):
#   rudder: CX 6.23 (16.5), CY 8.43 (43.3), CZ 0.98 (1.0), Cl 4.42 (20.4), Cm 3.18 (4.5), Cn 4.30 (80.7)
#   vertical_tail: CX 7.14 (21.6), CY 6.36 (62.4), CZ 1.38 (1.4), Cl 4.71 (31.8), Cm 4.11 (5.6), Cn 4.56 (119.9)
#   left_outboard_flap: CX 5.00 (12.8), CY 2.42 (2.4), CZ 1.69 (5.8), Cl 4.15 (35.8), Cm 2.62 (5.8), Cn 3.02 (4.4)
#   left_wingtip: CX 7.55 (19.3), CY 5.80 (5.8), CZ 2.36 (6.0), Cl 5.55 (60.5), Cm 3.29 (9.3), Cn 3.02 (3.2)
#   left_elevator: CX 17.08 (22.0), CY 1.63 (1.6), CZ 2.41 (5.7), Cl 1.83 (3.6), Cm 3.15 (37.7), Cn 2.06 (4.2)
#   left_stabilizer: CX 8.95 (17.4), CY 2.75 (2.7), CZ 1.99 (9.0), Cl 3.19 (13.0), Cm 3.48 (57.9), Cn 2.99 (7.0)
#   (199 terms in all damage increments)
# Trims vs the tables (38 of 40 cases trimmed on both, level/climb/turn 52-120 ft/s): max |d alpha| 1.15 deg, thrust 5.9 %,
#   elevator 4.88 deg; eigenvalue error |dl|/(|l|+0.05) median 5.8 %, 90th percentile 20.9 %.
# Level branch in V from 100 ft/s (tables / model): thrust limit 73.08 / 72.93 ft/s; end 50.94 / 52.92 ft/s
# Total 4213 terms. Mass, geometry, effectors and engines as in the reference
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
  at 0). Damage: the six dC6_damage cases (bas + ddscale/ddinc rate terms + lost surfaces), fraction parameters
  damage.<name>.)'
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
        0.5235987755982988, 0.6981317007977318, 0.9599310885968813, 1.2217304763960306, 1.4835298641951802]
      width: 0.05609986881410345
      pieces:
      - - coefficient: -3.186985293481646
          powers: {}
        - coefficient: 1.6869629195348272
          powers: {beta: 2}
        - coefficient: -53.9828943307485
          powers: {alpha: 1}
        - coefficient: -341.3808722777918
          powers: {alpha: 2}
        - coefficient: -802.3896939711541
          powers: {alpha: 3}
        - coefficient: 11.131056556431334
          powers: {alpha: 1, beta: 2}
        - coefficient: 11.27381630677583
          powers: {beta: 4}
        - coefficient: 139.96008131872225
          powers: {alpha: 1, beta: 4}
        - coefficient: 500.427228611966
          powers: {alpha: 2, beta: 4}
      - - coefficient: 1.8763413314951227
          powers: {}
        - coefficient: 2.155140169125866
          powers: {beta: 2}
        - coefficient: -2.4028518449623077
          powers: {alpha: 1}
        - coefficient: 435.53635964324343
          powers: {alpha: 2}
        - coefficient: 104.98694079338956
          powers: {alpha: 1, beta: 2}
        - coefficient: 717.8432735359378
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.20858163315025188
          powers: {beta: 4}
        - coefficient: 249.068598978267
          powers: {alpha: 1, beta: 4}
        - coefficient: 376.0764413916258
          powers: {alpha: 2, beta: 4}
        - coefficient: 18282.912929068527
          powers: {alpha: 3, beta: 4}
        - coefficient: -132.54887598087407
          powers: {alpha: 3}
        - coefficient: -0.13881109963011143
          powers: {beta: 1}
        - coefficient: 1.7770431280204197
          powers: {alpha: 1, beta: 1}
        - coefficient: 44.26495535020576
          powers: {alpha: 2, beta: 1}
        - coefficient: 218.85370127876897
          powers: {alpha: 3, beta: 1}
        - coefficient: 8846.994752591148
          powers: {alpha: 3, beta: 2}
      - - coefficient: -3.030444200689623
          powers: {}
        - coefficient: -10.695181083595847
          powers: {alpha: 1}
        - coefficient: -9.565929042859326
          powers: {beta: 2}
        - coefficient: 746.2348160031713
          powers: {alpha: 2}
        - coefficient: -81.03644897130837
          powers: {alpha: 1, beta: 2}
        - coefficient: -896.64903673753
          powers: {alpha: 3}
        - coefficient: -16.398061589138795
          powers: {beta: 4}
        - coefficient: -100.42765008397978
          powers: {alpha: 1, beta: 4}
        - coefficient: 2720.760031458212
          powers: {alpha: 2, beta: 4}
        - coefficient: 1949.7666676680544
          powers: {alpha: 2, beta: 2}
        - coefficient: 1.0408166807608468
          powers: {beta: 1}
        - coefficient: -5.761719492214708
          powers: {alpha: 1, beta: 1}
        - coefficient: 383.7306621568781
          powers: {alpha: 2, beta: 1}
        - coefficient: 1757.5870330749233
          powers: {alpha: 3, beta: 1}
        - coefficient: 5402.733134269035
          powers: {alpha: 3, beta: 2}
        - coefficient: 3314.6555037992043
          powers: {alpha: 3, beta: 4}
      - - coefficient: -2.3369447024301624
          powers: {}
        - coefficient: -40.91810932115869
          powers: {alpha: 1}
        - coefficient: -9.64744160980028
          powers: {beta: 2}
        - coefficient: -113.6984910233778
          powers: {alpha: 1, beta: 2}
        - coefficient: -416.9646790596722
          powers: {alpha: 2}
        - coefficient: -2.0692877848128624
          powers: {beta: 1}
        - coefficient: 2097.2679726318147
          powers: {alpha: 3}
        - coefficient: -15.044585144067817
          powers: {beta: 4}
        - coefficient: -1448.193168592035
          powers: {alpha: 2, beta: 2}
        - coefficient: 1340.7265121203332
          powers: {alpha: 3, beta: 2}
        - coefficient: -67.90513146850294
          powers: {alpha: 1, beta: 1}
        - coefficient: -190.58635602054406
          powers: {alpha: 1, beta: 4}
        - coefficient: -566.595846359897
          powers: {alpha: 2, beta: 1}
        - coefficient: -8.82618064918553
          powers: {beta: 3}
        - coefficient: -72.01489225942476
          powers: {alpha: 1, beta: 3}
        - coefficient: -259.79733459856436
          powers: {alpha: 2, beta: 3}
      - - coefficient: 1.0345463048088888
          powers: {}
        - coefficient: 24.76749666146488
          powers: {alpha: 1}
        - coefficient: 268.6021947836366
          powers: {alpha: 2}
        - coefficient: -0.869884793041096
          powers: {beta: 2}
        - coefficient: -1631.9203808500686
          powers: {alpha: 3}
        - coefficient: 112.57994305205945
          powers: {alpha: 1, beta: 2}
        - coefficient: 777.0995107239825
          powers: {alpha: 2, beta: 2}
        - coefficient: 3.4292395587035487
          powers: {beta: 1}
        - coefficient: 52.69080592278532
          powers: {beta: 3}
        - coefficient: 75.34220964391555
          powers: {alpha: 1, beta: 1}
        - coefficient: -132.1281150876385
          powers: {alpha: 1, beta: 3}
        - coefficient: -10.155553344711974
          powers: {beta: 4}
        - coefficient: 59.336951316009525
          powers: {alpha: 1, beta: 4}
        - coefficient: 356.9929609427618
          powers: {alpha: 2, beta: 4}
        - coefficient: -1013.5932344559376
          powers: {alpha: 3, beta: 2}
        - coefficient: 385.10123179164117
          powers: {alpha: 2, beta: 1}
        - coefficient: -2501.6752777476795
          powers: {alpha: 3, beta: 1}
      - - coefficient: -5.62141877523101
          powers: {}
        - coefficient: 11.970836664915561
          powers: {alpha: 1}
        - coefficient: -3.5239919229738588
          powers: {beta: 2}
        - coefficient: -119.2687674505187
          powers: {alpha: 1, beta: 2}
        - coefficient: -126.02660371365354
          powers: {alpha: 2, beta: 2}
        - coefficient: 1006.7458082405198
          powers: {alpha: 3, beta: 2}
        - coefficient: -9.88639009081767
          powers: {beta: 4}
        - coefficient: -157.7208316668988
          powers: {alpha: 2}
        - coefficient: 1039.556200932665
          powers: {alpha: 3}
        - coefficient: -2.007321940123123
          powers: {beta: 1}
        - coefficient: -16.187916287026017
          powers: {beta: 3}
        - coefficient: 68.66426910726294
          powers: {alpha: 1, beta: 3}
        - coefficient: 260.61547008162796
          powers: {alpha: 2, beta: 3}
        - coefficient: -25.97134988623723
          powers: {alpha: 1, beta: 4}
        - coefficient: -6.560053156146602
          powers: {alpha: 1, beta: 1}
        - coefficient: 165.14809484026466
          powers: {alpha: 2, beta: 1}
      - - coefficient: 3.15279874772767
          powers: {}
        - coefficient: 2.4942683333511266
          powers: {alpha: 1}
        - coefficient: 4.783881118811774
          powers: {beta: 2}
        - coefficient: 22.118917387262613
          powers: {alpha: 1, beta: 2}
        - coefficient: -62.955598811960265
          powers: {alpha: 2}
        - coefficient: 14.93679647513734
          powers: {beta: 4}
        - coefficient: -55.23489800989911
          powers: {alpha: 1, beta: 4}
        - coefficient: 1.4437146946489547
          powers: {beta: 1}
        - coefficient: -21.612531847984616
          powers: {alpha: 1, beta: 1}
        - coefficient: 31.387502704745057
          powers: {alpha: 2, beta: 1}
        - coefficient: -26.817756096852783
          powers: {beta: 3}
        - coefficient: 44.26572937549321
          powers: {alpha: 1, beta: 3}
        - coefficient: 9.878025471191268
          powers: {alpha: 2, beta: 3}
      - - coefficient: -10.800199249256448
          powers: {beta: 2}
        - coefficient: -4.318539220593422
          powers: {}
        - coefficient: -7.990419102736
          powers: {alpha: 1}
        - coefficient: 3.3713432765685822
          powers: {beta: 4}
        - coefficient: 16.003474305560573
          powers: {alpha: 1, beta: 2}
        - coefficient: 61.10790254975874
          powers: {alpha: 2}
      - - coefficient: 5.31180505045062
          powers: {beta: 2}
        - coefficient: 2.3420088548163456
          powers: {}
        - coefficient: -9.44512855142064
          powers: {alpha: 1}
        - coefficient: -10.172882265891152
          powers: {alpha: 2}
        - coefficient: -0.6827467055436728
          powers: {beta: 4}
        - coefficient: 42.28814820116224
          powers: {alpha: 3}
        - coefficient: 0.07928060707175205
          powers: {beta: 6}
        - coefficient: -0.16021845745454705
          powers: {alpha: 1, beta: 6}
        - coefficient: -22.334757360988306
          powers: {alpha: 1, beta: 2}
        - coefficient: 26.642873787814754
          powers: {alpha: 2, beta: 2}
      - - coefficient: -0.08984544072959616
          powers: {beta: 2}
        - coefficient: -0.20231978979782633
          powers: {}
        - coefficient: 0.12607525600581543
          powers: {beta: 4}
        - coefficient: 0.37120238558154584
          powers: {alpha: 1}
        - coefficient: 0.23645749001604008
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.18267349396467536
          powers: {alpha: 1, beta: 4}
      - - coefficient: 0.07190658320330616
          powers: {beta: 2}
        - coefficient: -0.031178724917751827
          powers: {}
        - coefficient: 0.047487341047351424
          powers: {alpha: 1}
        - coefficient: 0.03639782874886696
          powers: {beta: 4}
        - coefficient: -0.12405494433562499
          powers: {alpha: 1, beta: 4}
      - - coefficient: -0.24061837673696163
          powers: {}
        - coefficient: 0.9846722537869937
          powers: {alpha: 1}
        - coefficient: -1.405437202324481
          powers: {alpha: 2}
        - coefficient: 0.703856623441366
          powers: {alpha: 3}
        - coefficient: 0.1689860509186558
          powers: {beta: 2}
        - coefficient: -0.12098834992143
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.0916407662180623
          powers: {beta: 4}
      - - coefficient: 0.8420744107416605
          powers: {}
        - coefficient: -2.797654089913178
          powers: {alpha: 1}
        - coefficient: 0.4147501867001865
          powers: {beta: 2}
        - coefficient: -0.4031043063550393
          powers: {alpha: 1, beta: 2}
        - coefficient: 2.998038120597675
          powers: {alpha: 2}
        - coefficient: -0.4563753765088012
          powers: {beta: 4}
        - coefficient: 0.437709141546864
          powers: {alpha: 1, beta: 4}
        - coefficient: -1.0057466194981255
          powers: {alpha: 3}
      - - coefficient: -0.26085939591709784
          powers: {}
        - coefficient: 0.6849353478590561
          powers: {alpha: 1}
        - coefficient: 0.18850911761268416
          powers: {beta: 2}
        - coefficient: -0.1919201413912896
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.5979251274381958
          powers: {alpha: 2}
        - coefficient: 0.21233438764291243
          powers: {alpha: 3}
        - coefficient: -0.11171032777462803
          powers: {beta: 4}
        - coefficient: 0.11874527978740965
          powers: {alpha: 1, beta: 4}
      - - coefficient: -0.21719032889370726
          powers: {}
        - coefficient: 0.22984345422613767
          powers: {alpha: 1}
        - coefficient: 0.20326287000912188
          powers: {beta: 2}
        - coefficient: -0.19745769313344558
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.02559360322842272
          powers: {beta: 4}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: CX_elevator-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.14020619081737684
          powers: {elevator: 1}
        - coefficient: -0.01094563482251927
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.0345279584027793
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.11170269577666127
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.585637849240479
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -1.4546747086598633
          powers: {elevator: 1}
        - coefficient: -0.16549691601692232
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.8651982344282773
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -15.867716815053083
          powers: {alpha: 1, elevator: 1}
        - coefficient: -87.14026434437743
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.0026478555522353
          powers: {beta: 6, elevator: 1}
        - coefficient: -9.979285820816356
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -124.97819915026189
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: 13.186645682530374
          powers: {elevator: 1}
        - coefficient: -48.067973358867626
          powers: {alpha: 1, elevator: 1}
        - coefficient: 10.10273499444686
          powers: {beta: 6, elevator: 1}
        - coefficient: -47.07334198678089
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 21.064196735384634
          powers: {alpha: 2, elevator: 1}
        - coefficient: 809.5404824964411
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.07097166286371227
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.44417649419255717
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: -25.221244503451
          powers: {elevator: 1}
        - coefficient: 3.6132409418327858
          powers: {beta: 4, elevator: 1}
        - coefficient: -12.187995686395483
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 51.31356781724842
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.0415286277736686
          powers: {beta: 6, elevator: 1}
      - - coefficient: 1.397168532984094
          powers: {elevator: 1}
        - coefficient: 1.7155244761631099
          powers: {beta: 6, elevator: 1}
        - coefficient: -5.287679928481108
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -7.712949251580073
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.6006468543698957
          powers: {alpha: 2, elevator: 1}
        - coefficient: 16.873247993396163
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.932230284716861
          powers: {elevator: 1}
        - coefficient: -1.0120887867982915
          powers: {beta: 6, elevator: 1}
        - coefficient: 1.4316366664306261
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.555954229457196
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.4635860433783017
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.058331849174365895
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.1335275934980103
          powers: {beta: 3, elevator: 1}
      - - coefficient: -1.9810546411097225
          powers: {elevator: 1}
        - coefficient: 0.28163562085791954
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.07157198884377
          powers: {beta: 6, elevator: 1}
        - coefficient: -4.789800182596679
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 7.877907831742786
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.04093713419421554
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.08574825112666724
          powers: {beta: 3, elevator: 1}
        - coefficient: -10.217549657690551
          powers: {alpha: 2, elevator: 1}
        - coefficient: 4.476634524703329
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.8214429777997914
          powers: {beta: 4, elevator: 1}
      - - coefficient: 23.98986588435975
          powers: {beta: 2, elevator: 1}
        - coefficient: -85.19604922834313
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.009848679987188486
          powers: {elevator: 1}
        - coefficient: 16.14801714062957
          powers: {beta: 4, elevator: 1}
        - coefficient: -30.21987118554075
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.08316554404722541
          powers: {alpha: 1, elevator: 1}
        - coefficient: 101.0135435021402
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -39.29605756718336
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.09499865183095017
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.09093848027092138
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.22082076512507165
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.21057705963471482
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 6.48683865065649
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 5.103591538259856
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 0.23372468235522115
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.19620090308924118
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.15540867811480008
          powers: {elevator: 1}
        - coefficient: 5.797052869110767
          powers: {alpha: 1, elevator: 1}
        - coefficient: -9.722516681062466
          powers: {alpha: 2, elevator: 1}
        - coefficient: 3.740931190808029
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.5664520661277663
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 4.228550113373814
          powers: {alpha: 3, elevator: 1}
        - coefficient: -5.53162390693001
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.0939071317830664
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.05027663653428403
          powers: {beta: 5, elevator: 1}
      - - coefficient: 14.70976591712256
          powers: {elevator: 1}
        - coefficient: 0.3885560955778752
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.3848900962639741
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -31.908233798231755
          powers: {alpha: 1, elevator: 1}
        - coefficient: 22.349746158787262
          powers: {alpha: 2, elevator: 1}
        - coefficient: -4.9000387379652794
          powers: {alpha: 3, elevator: 1}
        - coefficient: -123.3349831230215
          powers: {beta: 2, elevator: 1}
        - coefficient: 248.41935801441747
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.419905911116058
          powers: {beta: 4, elevator: 1}
        - coefficient: -167.02623364504825
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 37.506604965144426
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.05327246689740779
          powers: {alpha: 1, beta: 4, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: blended
      name: CX_elevator-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -1.7359262666033617
          powers: {elevator: 1}
        - coefficient: -13.555865292182485
          powers: {alpha: 1, elevator: 1}
        - coefficient: -30.714668200558464
          powers: {alpha: 2, elevator: 1}
        - coefficient: 13.423285286656498
          powers: {beta: 6, elevator: 1}
        - coefficient: 63.403500189954585
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 2.0285441893756246
          powers: {elevator: 1}
        - coefficient: -20.84933590025256
          powers: {beta: 6, elevator: 1}
        - coefficient: 46.74912769182182
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -7.657214747254212
          powers: {alpha: 1, elevator: 1}
        - coefficient: 159.949561222838
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1861.478513195042
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: -5.57176605135626
          powers: {elevator: 1}
        - coefficient: 3.855530294452962
          powers: {alpha: 1, elevator: 1}
        - coefficient: 83.99001223629358
          powers: {beta: 6, elevator: 1}
        - coefficient: -199.63961189151334
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 119.02118801997491
          powers: {alpha: 2, elevator: 1}
        - coefficient: -358.6399748004795
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.26091407056914234
          powers: {elevator: 1}
        - coefficient: 11.516909307482669
          powers: {alpha: 1, elevator: 1}
        - coefficient: -23.516105979175126
          powers: {alpha: 2, elevator: 1}
        - coefficient: -168.5995224857206
          powers: {beta: 6, elevator: 1}
        - coefficient: 1046.7159185091325
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1831.828866766774
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -1.937303393602597
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.7415129672785565
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.2536959166472639
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.472139252820195
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 1.5504141826879483
          powers: {elevator: 1}
        - coefficient: 1.439567499404457
          powers: {beta: 4, elevator: 1}
        - coefficient: 79.18325949192173
          powers: {beta: 6, elevator: 1}
        - coefficient: -146.49417888109915
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -5.697806072835961
          powers: {alpha: 1, elevator: 1}
        - coefficient: 5.694320602320457
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.18170258637195408
          powers: {elevator: 1}
        - coefficient: 2.1122821061452592
          powers: {beta: 4, elevator: 1}
        - coefficient: 10.029907730065219
          powers: {beta: 6, elevator: 1}
        - coefficient: -13.849394972766433
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.09419701682823099
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.3525787902475724
          powers: {beta: 2, elevator: 1}
      - - coefficient: 1.848690500007915
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.1210568718609175
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.3259539769147841
          powers: {elevator: 1}
        - coefficient: -2.18078773128462
          powers: {beta: 4, elevator: 1}
        - coefficient: 7.323660499984902
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -6.088340167569873
          powers: {alpha: 1, elevator: 1}
        - coefficient: 8.297153394906857
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.658244297145732
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.06049807886201765
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.05753064833488225
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.467334924314507
          powers: {elevator: 1}
        - coefficient: 1.5078032872154636
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.021984996714415
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.8726321735281954
          powers: {alpha: 3, elevator: 1}
        - coefficient: -3.705523509560851
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.0423057369908113
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.342009685273454
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 9.562046751272186
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 119.85496952645644
          powers: {beta: 6, elevator: 1}
        - coefficient: -416.37867587833995
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 476.1428097796477
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -180.09465606770445
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -50.28855389534009
          powers: {beta: 4, elevator: 1}
        - coefficient: 100.25063460224133
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -44.41581121854307
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 5.003763996502238
          powers: {elevator: 1}
        - coefficient: -23.483700566473328
          powers: {alpha: 1, elevator: 1}
        - coefficient: 29.64570497448579
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.07250766615499601
          powers: {beta: 5, elevator: 1}
        - coefficient: -11.408015977502176
          powers: {alpha: 3, elevator: 1}
        - coefficient: 55.28999660931344
          powers: {beta: 2, elevator: 1}
        - coefficient: -99.52123193123195
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 43.76512112872872
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -15.714120615649767
          powers: {elevator: 1}
        - coefficient: 35.10508764340217
          powers: {alpha: 1, elevator: 1}
        - coefficient: -24.158486167283975
          powers: {alpha: 2, elevator: 1}
        - coefficient: 4.759314389775117
          powers: {alpha: 3, elevator: 1}
        - coefficient: 14.3291203029309
          powers: {beta: 4, elevator: 1}
        - coefficient: -6.678482391318527
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -6.091617053438244
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.516854393258614
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.5369353451556763
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.13521531426150563
          powers: {alpha: 1, beta: 5, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: blended
      name: CX_elevator-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.1049207113765839
          powers: {elevator: 1}
        - coefficient: 0.0887593950192173
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.0017926177098739524
          powers: {elevator: 1}
        - coefficient: -0.6085150141955061
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.040082566387761684
          powers: {elevator: 1}
        - coefficient: 1.0103251671819147
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.7282887026791303
          powers: {elevator: 1}
        - coefficient: 0.3015587494780771
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.125436320084809
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.4673774011963
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 0.06250156992624618
          powers: {elevator: 1}
        - coefficient: -0.36010230692785933
          powers: {beta: 2, elevator: 1}
        - coefficient: 8.804039579525227
          powers: {beta: 6, elevator: 1}
        - coefficient: -23.55468362760727
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.11206784281637695
          powers: {elevator: 1}
        - coefficient: -0.5914077330426658
          powers: {beta: 2, elevator: 1}
        - coefficient: 11.70701556035935
          powers: {beta: 6, elevator: 1}
        - coefficient: -20.236522302720484
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.03600563348096828
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.10393398701460281
          powers: {elevator: 1}
        - coefficient: -2.1209385839981305
          powers: {beta: 4, elevator: 1}
        - coefficient: 6.564191786448581
          powers: {beta: 6, elevator: 1}
        - coefficient: -7.800944999174725
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.0727708439640023
          powers: {elevator: 1}
        - coefficient: 0.18632792990275077
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.893654075883299
          powers: {beta: 4, elevator: 1}
        - coefficient: 5.034539627695362
          powers: {beta: 6, elevator: 1}
        - coefficient: -6.130540250520366
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -3.5100303447508523
          powers: {beta: 2, elevator: 1}
        - coefficient: 7.571953288616351
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.8696309273482137
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -10.210179108426637
          powers: {elevator: 1}
        - coefficient: 28.936660980167805
          powers: {alpha: 1, elevator: 1}
        - coefficient: -27.36282628645045
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.86524792227794
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.722877997819275
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.3634991109474861
          powers: {beta: 5, elevator: 1}
        - coefficient: 3.695560905256665
          powers: {elevator: 1}
        - coefficient: -7.247091215387617
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.081137286435892
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.596007521956116
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.5385661444059554
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.0241095627530385
          powers: {alpha: 1, beta: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: CX_elevator+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.05382660411960503
          powers: {elevator: 1}
      - - coefficient: 0.06098685532713755
          powers: {elevator: 1}
      - - coefficient: 0.06698023158547128
          powers: {elevator: 1}
      - - coefficient: 0.013453541987143557
          powers: {elevator: 1}
      - - coefficient: 0.08510734875811267
          powers: {elevator: 1}
      - - coefficient: 0.04095072009532208
          powers: {elevator: 1}
        - coefficient: 1.1182081548152152
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.04860781689733157
          powers: {elevator: 1}
        - coefficient: 0.47595847380487316
          powers: {beta: 4, elevator: 1}
      - - coefficient: 1.8335549088273404
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.4922393775921359
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.020062881056261465
          powers: {elevator: 1}
      - - coefficient: 1.2925640520197992
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.0752515805338092
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.206678622410291
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.9426225981109346
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.3738209775188153
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.2447747390283718
          powers: {elevator: 1}
        - coefficient: 0.141534461151262
          powers: {alpha: 1, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: polynomial
      name: CX_elevator+20
      terms:
      - coefficient: -0.0644062787472459
        powers: {elevator: 1}
      - coefficient: 0.9302047907989586
        powers: {alpha: 1, beta: 6, elevator: 1}
      - coefficient: 3.4688882922341313
        powers: {alpha: 4, beta: 6, elevator: 1}
      - coefficient: -0.5745228247729369
        powers: {alpha: 7, beta: 6, elevator: 1}
      - coefficient: -4.243202824916971
        powers: {alpha: 2, beta: 6, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: CX_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -0.2649390726326962
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.3162258716338566
          powers: {alpha: 1, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: CX_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.5039407413100839
          powers: {aileron: 1}
        - coefficient: 5.791215753360226
          powers: {alpha: 1, aileron: 1}
        - coefficient: 18.739657639904454
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.4454773740276775
          powers: {aileron: 1}
        - coefficient: -0.25513073435964534
          powers: {beta: 2, aileron: 1}
        - coefficient: 7.607773267163701
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -63.943407244405215
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.369789276328787
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.7435735100903836
          powers: {aileron: 1}
        - coefficient: -3.7017207458548715
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.23342122530282844
          powers: {aileron: 1}
      - - coefficient: -0.080487128968398
          powers: {aileron: 1}
      - - coefficient: 1.6386479487639614
          powers: {aileron: 1}
        - coefficient: -5.087865178505981
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.945808019432661
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.055540977414181375
          powers: {aileron: 1}
      - - coefficient: 6.554833721524138
          powers: {beta: 4, aileron: 1}
        - coefficient: -17.957897797534507
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 21.422241361333093
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -83.46215652232397
          powers: {beta: 2, aileron: 1}
        - coefficient: 261.3792860685905
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -274.670670145143
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 96.4092218170885
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.3394290045090193
          powers: {aileron: 1}
        - coefficient: -0.38815840638158305
          powers: {alpha: 1, aileron: 1}
        - coefficient: -9.788925319601038
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 408.7001571441204
          powers: {beta: 2, aileron: 1}
        - coefficient: -1010.9888771222159
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 812.5387640609791
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -209.92593873390692
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 2.902369136041825
          powers: {aileron: 1}
        - coefficient: -5.554607936038168
          powers: {alpha: 1, aileron: 1}
        - coefficient: 2.608725196888144
          powers: {alpha: 2, aileron: 1}
        - coefficient: -670.1656205123071
          powers: {beta: 4, aileron: 1}
        - coefficient: 1722.3388345027586
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1447.7765749183864
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 396.0852149807105
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 91.99525400147837
          powers: {aileron: 1}
        - coefficient: -174.26359876180808
          powers: {alpha: 1, aileron: 1}
        - coefficient: 107.50237555690197
          powers: {alpha: 2, aileron: 1}
        - coefficient: -360.15334171319455
          powers: {beta: 2, aileron: 1}
        - coefficient: 527.5022291880292
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1529.8687723268458
          powers: {beta: 6, aileron: 1}
        - coefficient: -2863.852690442209
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 1721.0625909564171
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -325.19636042733146
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -192.3656195782259
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -21.274280893663448
          powers: {alpha: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: CX_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.5039407413100839
          powers: {aileron: 1}
        - coefficient: -5.791215753360226
          powers: {alpha: 1, aileron: 1}
        - coefficient: -18.739657639904454
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.4454773740276775
          powers: {aileron: 1}
        - coefficient: 0.25513073435964534
          powers: {beta: 2, aileron: 1}
        - coefficient: -7.607773267163701
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 63.943407244405215
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.369789276328787
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.7435735100903836
          powers: {aileron: 1}
        - coefficient: 3.7017207458548715
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.23342122530282844
          powers: {aileron: 1}
      - - coefficient: 0.080487128968398
          powers: {aileron: 1}
      - - coefficient: -1.6386479487639614
          powers: {aileron: 1}
        - coefficient: 5.087865178505981
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3.945808019432661
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.055540977414181375
          powers: {aileron: 1}
      - - coefficient: -6.554833721524138
          powers: {beta: 4, aileron: 1}
        - coefficient: 17.957897797534507
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -21.422241361333093
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 83.46215652232397
          powers: {beta: 2, aileron: 1}
        - coefficient: -261.3792860685905
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 274.670670145143
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -96.4092218170885
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.3394290045090193
          powers: {aileron: 1}
        - coefficient: 0.38815840638158305
          powers: {alpha: 1, aileron: 1}
        - coefficient: 9.788925319601038
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -408.7001571441204
          powers: {beta: 2, aileron: 1}
        - coefficient: 1010.9888771222159
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -812.5387640609791
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 209.92593873390692
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -2.902369136041825
          powers: {aileron: 1}
        - coefficient: 5.554607936038168
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.608725196888144
          powers: {alpha: 2, aileron: 1}
        - coefficient: 670.1656205123071
          powers: {beta: 4, aileron: 1}
        - coefficient: -1722.3388345027586
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1447.7765749183864
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -396.0852149807105
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -91.99525400147837
          powers: {aileron: 1}
        - coefficient: 174.26359876180808
          powers: {alpha: 1, aileron: 1}
        - coefficient: -107.50237555690197
          powers: {alpha: 2, aileron: 1}
        - coefficient: 360.15334171319455
          powers: {beta: 2, aileron: 1}
        - coefficient: -527.5022291880292
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1529.8687723268458
          powers: {beta: 6, aileron: 1}
        - coefficient: 2863.852690442209
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -1721.0625909564171
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 325.19636042733146
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 192.3656195782259
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 21.274280893663448
          powers: {alpha: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: CX_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 0.1540493644680139
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.2391121804000424
          powers: {alpha: 1, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        aileron: [-0.3173325912716963, 0.3173325912716963]
      scale: 1.0
    - kind: blended
      name: CX_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.8453859693202596
          powers: {aileron: 1}
        - coefficient: -10.146683514322307
          powers: {alpha: 1, aileron: 1}
        - coefficient: -37.55321371198776
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.6053222668257394
          powers: {aileron: 1}
        - coefficient: -7.168444317392988
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.5851062596005907
          powers: {aileron: 1}
        - coefficient: -1.6595095470459202
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.0027725688944640796
          powers: {aileron: 1}
      - - coefficient: -0.019812023622821688
          powers: {aileron: 1}
      - - coefficient: -0.011852111810575548
          powers: {aileron: 1}
      - - coefficient: -0.05563748992767404
          powers: {aileron: 1}
      - - coefficient: 2.576064058565365
          powers: {aileron: 1}
        - coefficient: -5.8733086925864
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.3274515679226346
          powers: {alpha: 2, aileron: 1}
        - coefficient: 167.07985471993652
          powers: {beta: 2, aileron: 1}
        - coefficient: -527.055366312686
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 557.7275185588794
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -197.64291348929368
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -136.61663246325338
          powers: {beta: 4, aileron: 1}
        - coefficient: 403.4671110590351
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -402.06302140608676
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 134.96325528176325
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -356.5937847030551
          powers: {beta: 2, aileron: 1}
        - coefficient: 954.7568109212666
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -838.5063371249579
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -10.776062410648708
          powers: {aileron: 1}
        - coefficient: 18.432533298894896
          powers: {alpha: 1, aileron: 1}
        - coefficient: -7.888622066217228
          powers: {alpha: 2, aileron: 1}
        - coefficient: 710.7038334317348
          powers: {beta: 4, aileron: 1}
        - coefficient: -1895.9863347068188
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1668.8966721854351
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -484.4714756469731
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 241.33706430331773
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 197.99854760482313
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.3344931520183776
          powers: {aileron: 1}
        - coefficient: -1610.8716031017768
          powers: {beta: 6, aileron: 1}
        - coefficient: 3324.258325773543
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -2226.7836058559797
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 478.7384401162276
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -314.04564530245653
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 3.5905894977191313
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.4151662559445644
          powers: {alpha: 2, aileron: 1}
        - coefficient: 124.2952927492934
          powers: {alpha: 2, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: CX_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.8453859693202596
          powers: {aileron: 1}
        - coefficient: 10.146683514322307
          powers: {alpha: 1, aileron: 1}
        - coefficient: 37.55321371198776
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.6053222668257394
          powers: {aileron: 1}
        - coefficient: 7.168444317392988
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.5851062596005907
          powers: {aileron: 1}
        - coefficient: 1.6595095470459202
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.0027725688944640796
          powers: {aileron: 1}
      - - coefficient: 0.019812023622821688
          powers: {aileron: 1}
      - - coefficient: 0.011852111810575548
          powers: {aileron: 1}
      - - coefficient: 0.05563748992767404
          powers: {aileron: 1}
      - - coefficient: -2.576064058565365
          powers: {aileron: 1}
        - coefficient: 5.8733086925864
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3.3274515679226346
          powers: {alpha: 2, aileron: 1}
        - coefficient: -167.07985471993652
          powers: {beta: 2, aileron: 1}
        - coefficient: 527.055366312686
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -557.7275185588794
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 197.64291348929368
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 136.61663246325338
          powers: {beta: 4, aileron: 1}
        - coefficient: -403.4671110590351
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 402.06302140608676
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -134.96325528176325
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 356.5937847030551
          powers: {beta: 2, aileron: 1}
        - coefficient: -954.7568109212666
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 838.5063371249579
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 10.776062410648708
          powers: {aileron: 1}
        - coefficient: -18.432533298894896
          powers: {alpha: 1, aileron: 1}
        - coefficient: 7.888622066217228
          powers: {alpha: 2, aileron: 1}
        - coefficient: -710.7038334317348
          powers: {beta: 4, aileron: 1}
        - coefficient: 1895.9863347068188
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1668.8966721854351
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 484.4714756469731
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -241.33706430331773
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -197.99854760482313
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.3344931520183776
          powers: {aileron: 1}
        - coefficient: 1610.8716031017768
          powers: {beta: 6, aileron: 1}
        - coefficient: -3324.258325773543
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 2226.7836058559797
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -478.7384401162276
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 314.04564530245653
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.5905894977191313
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.4151662559445644
          powers: {alpha: 2, aileron: 1}
        - coefficient: -124.2952927492934
          powers: {alpha: 2, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: blended
      name: CX_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -0.30275198787579183
          powers: {beta: 1, rudder: 1}
        - coefficient: 13.173661953790864
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -21.736904492282893
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 9.04923941143635
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 55.246862003654236
          powers: {beta: 1, rudder: 1}
        - coefficient: -86.52093019718394
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 34.23687731114669
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1.1386443081673743
          powers: {beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: CX_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.03956822701473722
          powers: {rudder: 1}
      - - coefficient: 0.03792565830098412
          powers: {rudder: 1}
      - - coefficient: 0.06351969797830447
          powers: {rudder: 1}
      - - coefficient: 0.03885125699100036
          powers: {rudder: 1}
      - - coefficient: 0.029541714009838568
          powers: {rudder: 1}
      - - coefficient: 0.02064000008016621
          powers: {rudder: 1}
      - - coefficient: 0.016380024389071754
          powers: {rudder: 1}
      - - coefficient: 99.95291266327062
          powers: {beta: 2, rudder: 1}
        - coefficient: -333.42429624682654
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 370.72949536264844
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -137.30745504565166
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -449.52565560429287
          powers: {beta: 2, rudder: 1}
        - coefficient: 1224.4045943556853
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -1103.386217710375
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 329.0873602325802
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 652.3798768473509
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.029758123027522777
          powers: {rudder: 1}
        - coefficient: -0.0003741720994730473
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1738.792631294956
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 1539.6103541749333
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -452.87443419355014
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: 314.4792131701099
          powers: {beta: 2, rudder: 1}
        - coefficient: -528.6198149454322
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 221.5807786032317
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -534.1050238571336
          powers: {beta: 4, rudder: 1}
        - coefficient: 875.8544319351103
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -359.541131808483
          powers: {alpha: 2, beta: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: CX_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.03956822701473722
          powers: {rudder: 1}
      - - coefficient: -0.03792565830098412
          powers: {rudder: 1}
      - - coefficient: -0.06351969797830447
          powers: {rudder: 1}
      - - coefficient: -0.03885125699100036
          powers: {rudder: 1}
      - - coefficient: -0.029541714009838568
          powers: {rudder: 1}
      - - coefficient: -0.02064000008016621
          powers: {rudder: 1}
      - - coefficient: -0.016380024389071754
          powers: {rudder: 1}
      - - coefficient: -99.95291266327062
          powers: {beta: 2, rudder: 1}
        - coefficient: 333.42429624682654
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -370.72949536264844
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 137.30745504565166
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 449.52565560429287
          powers: {beta: 2, rudder: 1}
        - coefficient: -1224.4045943556853
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1103.386217710375
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -329.0873602325802
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -652.3798768473509
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.029758123027522777
          powers: {rudder: 1}
        - coefficient: 0.0003741720994730473
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1738.792631294956
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -1539.6103541749333
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 452.87443419355014
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: -314.4792131701099
          powers: {beta: 2, rudder: 1}
        - coefficient: 528.6198149454322
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -221.5807786032317
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 534.1050238571336
          powers: {beta: 4, rudder: 1}
        - coefficient: -875.8544319351103
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 359.541131808483
          powers: {alpha: 2, beta: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: CX_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 12.415054261662775
          powers: {beta: 3, rudder: 1}
        - coefficient: -28.813886530736983
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 21.992669880570308
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -5.50355084083911
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: 15.778647359634697
          powers: {beta: 5, rudder: 1}
        - coefficient: -23.88295510198594
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 9.11911972453398
          powers: {alpha: 2, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.4759988869075444, 0.4759988869075444]
      scale: 1.0
    - kind: blended
      name: CX_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.049164699272664494
          powers: {rudder: 1}
      - - coefficient: -0.04191575734755269
          powers: {rudder: 1}
      - - coefficient: -0.06296011294016447
          powers: {rudder: 1}
      - - coefficient: -0.0394488256884876
          powers: {rudder: 1}
      - - coefficient: -0.024606726883959002
          powers: {rudder: 1}
      - - coefficient: -0.02464360687128916
          powers: {rudder: 1}
      - - coefficient: -0.027002235742607787
          powers: {rudder: 1}
      - - coefficient: -0.0026115953638916377
          powers: {rudder: 1}
        - coefficient: -0.004082827530599877
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -246.99656112288864
          powers: {beta: 6, rudder: 1}
        - coefficient: 620.4779162036615
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -515.1307300043806
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 141.40863664005997
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 5.624034988652752
          powers: {beta: 4, rudder: 1}
        - coefficient: 4.632497976144118
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -24.28877984594728
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 13.351760770062599
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -7.7437485548426
          powers: {beta: 2, rudder: 1}
        - coefficient: 13.997008785214783
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -6.07810804887096
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 0.010848578040645363
          powers: {rudder: 1}
        - coefficient: 193.28028696034826
          powers: {beta: 6, rudder: 1}
        - coefficient: -293.6345941127005
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 111.38606422958345
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -74.17982441930893
          powers: {beta: 2, rudder: 1}
        - coefficient: 119.49415646421521
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -55.86374083964461
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 5.919013871241913
          powers: {alpha: 3, beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02379994434537722, 0.49979883125292157]
      scale: 1.0
    - kind: blended
      name: CX_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.049164699272664494
          powers: {rudder: 1}
      - - coefficient: 0.04191575734755269
          powers: {rudder: 1}
      - - coefficient: 0.06296011294016447
          powers: {rudder: 1}
      - - coefficient: 0.0394488256884876
          powers: {rudder: 1}
      - - coefficient: 0.024606726883959002
          powers: {rudder: 1}
      - - coefficient: 0.02464360687128916
          powers: {rudder: 1}
      - - coefficient: 0.027002235742607787
          powers: {rudder: 1}
      - - coefficient: 0.0026115953638916377
          powers: {rudder: 1}
        - coefficient: 0.004082827530599877
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 246.99656112288864
          powers: {beta: 6, rudder: 1}
        - coefficient: -620.4779162036615
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 515.1307300043806
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -141.40863664005997
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: -5.624034988652752
          powers: {beta: 4, rudder: 1}
        - coefficient: -4.632497976144118
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 24.28877984594728
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -13.351760770062599
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 7.7437485548426
          powers: {beta: 2, rudder: 1}
        - coefficient: -13.997008785214783
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 6.07810804887096
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: -0.010848578040645363
          powers: {rudder: 1}
        - coefficient: -193.28028696034826
          powers: {beta: 6, rudder: 1}
        - coefficient: 293.6345941127005
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -111.38606422958345
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 74.17982441930893
          powers: {beta: 2, rudder: 1}
        - coefficient: -119.49415646421521
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 55.86374083964461
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -5.919013871241913
          powers: {alpha: 3, beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: blended
      name: CX_q_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988, 0.6981317007977318, 0.9599310885968813, 1.2217304763960306, 1.4835298641951802]
      width: 0.05609986881410345
      pieces:
      - - coefficient: 33522.720024041344
          powers: {q_hat: 2}
        - coefficient: 662459.4436219743
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 4903400.361219956
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 13566919.373331146
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -19.114561426579
          powers: {q_hat: 1}
        - coefficient: -113.01207534452942
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -9.149649268375668
          powers: {q_hat: 1}
        - coefficient: -707.4003685146109
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -2265.2414044328243
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 8245.402841923293
          powers: {q_hat: 2}
        - coefficient: 691359.0134928307
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 1013900.2752482776
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -75765.5266122742
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: 62.68428950337044
          powers: {q_hat: 1}
        - coefficient: 346.81958290673174
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -88778.0590988336
          powers: {q_hat: 2}
        - coefficient: -68460.85637929698
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -10702.122107891546
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 22629.75204297621
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 11242541.880172076
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -104202900.72362565
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 91.58733759827726
          powers: {q_hat: 1}
        - coefficient: 1608.666785240652
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -34738.80812931795
          powers: {q_hat: 2}
        - coefficient: -71125.95438565317
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 3687566.4817302595
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -498527.4399588012
          powers: {q_hat: 3}
      - - coefficient: -279.3896462639024
          powers: {q_hat: 1}
        - coefficient: 84829.01655784357
          powers: {q_hat: 2}
        - coefficient: 305286.9290882989
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 2486745.7579954765
          powers: {q_hat: 3}
        - coefficient: -37811106.777764246
          powers: {alpha: 1, q_hat: 3}
        - coefficient: 1247782.825709225
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -32882579.190298032
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 157.92588397662848
          powers: {q_hat: 1}
        - coefficient: -8014.216583883997
          powers: {q_hat: 2}
        - coefficient: 177571.3760993881
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 2050846.131460427
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -2272.776276434721
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 21374.090633496417
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -54062.0943151732
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 2171194.26955519
          powers: {q_hat: 3}
        - coefficient: 59931015.62520959
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -387266798.9625347
          powers: {alpha: 2, q_hat: 3}
        - coefficient: 182382486.3438549
          powers: {alpha: 3, q_hat: 3}
      - - coefficient: -182.07582953396093
          powers: {q_hat: 1}
        - coefficient: 51714.81343664285
          powers: {q_hat: 2}
        - coefficient: -269.1320682319843
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 3702028.775294116
          powers: {q_hat: 3}
        - coefficient: 26089770.828093495
          powers: {alpha: 1, q_hat: 3}
        - coefficient: 93072.94604892256
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -1063642.2574983172
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: 731.89419086757
          powers: {q_hat: 1}
        - coefficient: -39003.97065836563
          powers: {q_hat: 2}
        - coefficient: -1800.2994624247478
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -19830.574021290035
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -5806742.223663708
          powers: {q_hat: 3}
        - coefficient: 533042.4549420408
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: 8133570.351275401
          powers: {q_hat: 3}
        - coefficient: 7578.654507322472
          powers: {q_hat: 2}
        - coefficient: -19937423.49619093
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -63822.58986043508
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 58347.25160844405
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 18.83302355862937
          powers: {q_hat: 1}
      - - coefficient: 32214.424798088276
          powers: {q_hat: 2}
        - coefficient: 3475403.5622804346
          powers: {q_hat: 3}
        - coefficient: -12719547.160758978
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -133241.60466055814
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 138082.38134500108
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 10770.635626755764
          powers: {alpha: 3, q_hat: 2}
        - coefficient: 11887234.216657406
          powers: {alpha: 2, q_hat: 3}
      - - coefficient: -28.350367590132144
          powers: {q_hat: 1}
        - coefficient: 99.89283972752594
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -88.68728756432307
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -9890.477691710787
          powers: {q_hat: 2}
        - coefficient: 28397.587629635822
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -11575.345735402694
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -14430.993507440391
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 6944.547806110467
          powers: {q_hat: 2}
        - coefficient: -28866.87491688886
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 39397.41845653584
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 0.42911490459265983
          powers: {q_hat: 1}
        - coefficient: -17567.416844027975
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -5108.436717758692
          powers: {q_hat: 2}
        - coefficient: 0.11623562091850016
          powers: {q_hat: 1}
        - coefficient: 16007.430995591805
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -16324.485803548218
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 5535.803611550051
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 110.57245185574631
          powers: {q_hat: 2}
      - - coefficient: 110.86882953121562
          powers: {q_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
    CY:
    - kind: blended
      name: CY_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.9854015106834877
          powers: {beta: 1}
      - - coefficient: -0.9863563800008192
          powers: {beta: 1}
      - - coefficient: -1.120192537288504
          powers: {beta: 1}
      - - coefficient: -0.5640980930562193
          powers: {beta: 1}
        - coefficient: -1.1739113869205506
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.372259297415347
          powers: {beta: 1}
        - coefficient: 1.026447379715332
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.883301191922723
          powers: {beta: 1}
        - coefficient: 1.2705790094662732
          powers: {alpha: 1, beta: 1}
      - - coefficient: -3.051504573140608
          powers: {beta: 1}
        - coefficient: 4.574038170544453
          powers: {alpha: 1, beta: 1}
        - coefficient: -2.7484732142032198
          powers: {alpha: 2, beta: 1}
      - - coefficient: 13.096340794873994
          powers: {beta: 1}
        - coefficient: -51.92059367549684
          powers: {beta: 3}
        - coefficient: 186.0426969113844
          powers: {alpha: 1, beta: 3}
        - coefficient: -46.75668488656406
          powers: {alpha: 1, beta: 1}
        - coefficient: 51.01728760489417
          powers: {alpha: 2, beta: 1}
        - coefficient: -18.345653337865716
          powers: {alpha: 3, beta: 1}
        - coefficient: 86.8697455012283
          powers: {beta: 5}
        - coefficient: -312.7097640374102
          powers: {alpha: 1, beta: 5}
        - coefficient: -221.0374025114437
          powers: {alpha: 2, beta: 3}
        - coefficient: 87.11313679065485
          powers: {alpha: 3, beta: 3}
        - coefficient: 373.22564311784583
          powers: {alpha: 2, beta: 5}
        - coefficient: -147.76406655197715
          powers: {alpha: 3, beta: 5}
      - - coefficient: -26.973708638021037
          powers: {beta: 1}
        - coefficient: 65.34391458240088
          powers: {beta: 3}
        - coefficient: -24.151402156037484
          powers: {beta: 5}
        - coefficient: 65.6256623390412
          powers: {alpha: 1, beta: 5}
        - coefficient: 61.86609375986691
          powers: {alpha: 1, beta: 1}
        - coefficient: -156.4276265280867
          powers: {alpha: 1, beta: 3}
        - coefficient: -39.026203227964764
          powers: {alpha: 2, beta: 5}
        - coefficient: -46.04778598488281
          powers: {alpha: 2, beta: 1}
        - coefficient: 107.6392243455723
          powers: {alpha: 2, beta: 3}
        - coefficient: 10.249464401338175
          powers: {alpha: 3, beta: 1}
        - coefficient: -17.820664439917298
          powers: {alpha: 3, beta: 3}
      - - coefficient: 7.4257098766292495
          powers: {beta: 1}
        - coefficient: -34.16164420633824
          powers: {beta: 3}
        - coefficient: 38.47721467128548
          powers: {beta: 5}
        - coefficient: -33.01377716029486
          powers: {alpha: 1, beta: 5}
        - coefficient: -9.260583989322168
          powers: {alpha: 1, beta: 1}
        - coefficient: 1.6849263147543718
          powers: {alpha: 2, beta: 1}
        - coefficient: 29.677905011492896
          powers: {alpha: 1, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: CY_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 6.291665538335851
          powers: {beta: 5, aileron: 1}
      - - coefficient: -3.67790644755742
          powers: {beta: 5, aileron: 1}
        - coefficient: 25.928486105758306
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -708.1502606210064
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 11.806628316069693
          powers: {beta: 5, aileron: 1}
      - - coefficient: -1.1794230514333137
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.3657957907361265
          powers: {beta: 1, aileron: 1}
      - - coefficient: -13.91500471519171
          powers: {beta: 1, aileron: 1}
        - coefficient: 60.99503063921121
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -63.84963854509172
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -176.7398240938526
          powers: {beta: 1, aileron: 1}
        - coefficient: 757.9259189708073
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1044.8053648523307
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 460.09242674756746
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 699.0292262144486
          powers: {beta: 3, aileron: 1}
        - coefficient: -1089.769975186476
          powers: {beta: 5, aileron: 1}
        - coefficient: 3062.488707879024
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2162.0338150428524
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1979.9763818264662
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1411.4459507444396
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -137.3614974618513
          powers: {beta: 1, aileron: 1}
        - coefficient: 600.2736564675284
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -827.0588255982751
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 365.36706379818247
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 79.61464114277751
          powers: {beta: 3, aileron: 1}
        - coefficient: -1890.3180171154645
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3715.171472398895
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1932.0753749488458
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 2125.7435734723886
          powers: {beta: 5, aileron: 1}
        - coefficient: -4503.006718297112
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2418.0425643675567
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 2537.1772453995054
          powers: {beta: 1, aileron: 1}
        - coefficient: -6020.936209803518
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3690.331386304713
          powers: {beta: 3, aileron: 1}
        - coefficient: 10284.809515004654
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2450.8830757781234
          powers: {beta: 5, aileron: 1}
        - coefficient: 3774.4724493758654
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1377.0912859944988
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 4579.447938004465
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1083.213188023239
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -9098.58471028768
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2520.4229104419524
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 2527.0405382786903
          powers: {beta: 1, aileron: 1}
        - coefficient: 4760.657366283161
          powers: {beta: 3, aileron: 1}
        - coefficient: -7327.907229653938
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -18300.056267076445
          powers: {beta: 5, aileron: 1}
        - coefficient: 38387.26654621558
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -26402.27035422414
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -6848.353719918798
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 5975.610938095609
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1669.9706367534022
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2740.664979007769
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 5978.014144954664
          powers: {alpha: 3, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: CY_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -6.291665538335851
          powers: {beta: 5, aileron: 1}
      - - coefficient: 3.67790644755742
          powers: {beta: 5, aileron: 1}
        - coefficient: -25.928486105758306
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 708.1502606210064
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -11.806628316069693
          powers: {beta: 5, aileron: 1}
      - - coefficient: 1.1794230514333137
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.3657957907361265
          powers: {beta: 1, aileron: 1}
      - - coefficient: 13.91500471519171
          powers: {beta: 1, aileron: 1}
        - coefficient: -60.99503063921121
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 63.84963854509172
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 176.7398240938526
          powers: {beta: 1, aileron: 1}
        - coefficient: -757.9259189708073
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1044.8053648523307
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -460.09242674756746
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -699.0292262144486
          powers: {beta: 3, aileron: 1}
        - coefficient: 1089.769975186476
          powers: {beta: 5, aileron: 1}
        - coefficient: -3062.488707879024
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2162.0338150428524
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1979.9763818264662
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1411.4459507444396
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 137.3614974618513
          powers: {beta: 1, aileron: 1}
        - coefficient: -600.2736564675284
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 827.0588255982751
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -365.36706379818247
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -79.61464114277751
          powers: {beta: 3, aileron: 1}
        - coefficient: 1890.3180171154645
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -3715.171472398895
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1932.0753749488458
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -2125.7435734723886
          powers: {beta: 5, aileron: 1}
        - coefficient: 4503.006718297112
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2418.0425643675567
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -2537.1772453995054
          powers: {beta: 1, aileron: 1}
        - coefficient: 6020.936209803518
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 3690.331386304713
          powers: {beta: 3, aileron: 1}
        - coefficient: -10284.809515004654
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2450.8830757781234
          powers: {beta: 5, aileron: 1}
        - coefficient: -3774.4724493758654
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1377.0912859944988
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -4579.447938004465
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1083.213188023239
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 9098.58471028768
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2520.4229104419524
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -2527.0405382786903
          powers: {beta: 1, aileron: 1}
        - coefficient: -4760.657366283161
          powers: {beta: 3, aileron: 1}
        - coefficient: 7327.907229653938
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 18300.056267076445
          powers: {beta: 5, aileron: 1}
        - coefficient: -38387.26654621558
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 26402.27035422414
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 6848.353719918798
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -5975.610938095609
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1669.9706367534022
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2740.664979007769
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -5978.014144954664
          powers: {alpha: 3, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: CY_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - - coefficient: -0.08071110033519298
          powers: {aileron: 1}
      - []
      - - coefficient: -0.04197488243190166
          powers: {aileron: 1}
      - - coefficient: -0.1614592211208332
          powers: {aileron: 1}
        - coefficient: 0.14262125462344985
          powers: {alpha: 1, aileron: 1}
      - []
      - []
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        aileron: [-0.3173325912716963, 0.3173325912716963]
      scale: 1.0
    - kind: blended
      name: CY_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 61.502185946024134
          powers: {beta: 5, aileron: 1}
        - coefficient: 939.578604685925
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 6090.666388371445
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 17700.291109121594
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -50.25493178771357
          powers: {beta: 5, aileron: 1}
        - coefficient: 318.0567084830237
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -7.734932660048344
          powers: {beta: 5, aileron: 1}
      - - coefficient: 2.8609233486799845
          powers: {beta: 5, aileron: 1}
      - []
      - - coefficient: 22.596471081261438
          powers: {beta: 3, aileron: 1}
        - coefficient: -70.32044175551384
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 56.400988618020875
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -4.25698519945133
          powers: {beta: 1, aileron: 1}
        - coefficient: 7.15556148549798
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 3.732286574682946
          powers: {beta: 3, aileron: 1}
        - coefficient: 73.40952370887491
          powers: {beta: 1, aileron: 1}
        - coefficient: -376.1464888508982
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 612.1841515983912
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -322.4673068877621
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -4.3548193709959335
          powers: {beta: 5, aileron: 1}
      - - coefficient: 188.77504206979333
          powers: {beta: 1, aileron: 1}
        - coefficient: -502.1700916963226
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 428.2675633445256
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -113.76422687433337
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -559.7809086890406
          powers: {beta: 3, aileron: 1}
        - coefficient: -29.727224338303138
          powers: {beta: 5, aileron: 1}
        - coefficient: 1821.5602695225007
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1916.954638515265
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 659.5269775815366
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 22.738469763253892
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -1424.3807943371542
          powers: {beta: 1, aileron: 1}
        - coefficient: 3274.2012479271216
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -2427.7975063080944
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 568.3214002206139
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2217.2451012393194
          powers: {beta: 3, aileron: 1}
        - coefficient: -5647.988006768928
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 4758.496656490282
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1318.7326326370824
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 865.8190783283684
          powers: {beta: 5, aileron: 1}
        - coefficient: -1517.5163021676274
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 654.3539598355784
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -780.6371561222587
          powers: {beta: 1, aileron: 1}
        - coefficient: 2568.7320897673862
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -2542.976407288196
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3979.6642351712044
          powers: {beta: 3, aileron: 1}
        - coefficient: 6295.771026969958
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 9297.522123562443
          powers: {beta: 5, aileron: 1}
        - coefficient: -18719.614067241975
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 12073.375780090215
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -2450.719171268162
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -2476.4360692391406
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 785.2129516761961
          powers: {alpha: 3, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: CY_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -61.502185946024134
          powers: {beta: 5, aileron: 1}
        - coefficient: -939.578604685925
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -6090.666388371445
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -17700.291109121594
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 50.25493178771357
          powers: {beta: 5, aileron: 1}
        - coefficient: -318.0567084830237
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 7.734932660048344
          powers: {beta: 5, aileron: 1}
      - - coefficient: -2.8609233486799845
          powers: {beta: 5, aileron: 1}
      - []
      - - coefficient: -22.596471081261438
          powers: {beta: 3, aileron: 1}
        - coefficient: 70.32044175551384
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -56.400988618020875
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4.25698519945133
          powers: {beta: 1, aileron: 1}
        - coefficient: -7.15556148549798
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -3.732286574682946
          powers: {beta: 3, aileron: 1}
        - coefficient: -73.40952370887491
          powers: {beta: 1, aileron: 1}
        - coefficient: 376.1464888508982
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -612.1841515983912
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 322.4673068877621
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 4.3548193709959335
          powers: {beta: 5, aileron: 1}
      - - coefficient: -188.77504206979333
          powers: {beta: 1, aileron: 1}
        - coefficient: 502.1700916963226
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -428.2675633445256
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 113.76422687433337
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 559.7809086890406
          powers: {beta: 3, aileron: 1}
        - coefficient: 29.727224338303138
          powers: {beta: 5, aileron: 1}
        - coefficient: -1821.5602695225007
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1916.954638515265
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -659.5269775815366
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -22.738469763253892
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 1424.3807943371542
          powers: {beta: 1, aileron: 1}
        - coefficient: -3274.2012479271216
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 2427.7975063080944
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -568.3214002206139
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2217.2451012393194
          powers: {beta: 3, aileron: 1}
        - coefficient: 5647.988006768928
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -4758.496656490282
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1318.7326326370824
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -865.8190783283684
          powers: {beta: 5, aileron: 1}
        - coefficient: 1517.5163021676274
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -654.3539598355784
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 780.6371561222587
          powers: {beta: 1, aileron: 1}
        - coefficient: -2568.7320897673862
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 2542.976407288196
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3979.6642351712044
          powers: {beta: 3, aileron: 1}
        - coefficient: -6295.771026969958
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -9297.522123562443
          powers: {beta: 5, aileron: 1}
        - coefficient: 18719.614067241975
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -12073.375780090215
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2450.719171268162
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 2476.4360692391406
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -785.2129516761961
          powers: {alpha: 3, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: blended
      name: CY_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.10175648601587771
          powers: {rudder: 1}
      - - coefficient: 0.06715353950440364
          powers: {rudder: 1}
      - - coefficient: 0.1657223649890365
          powers: {rudder: 1}
      - - coefficient: 0.025774428463472655
          powers: {rudder: 1}
      - - coefficient: 0.14993735160498495
          powers: {rudder: 1}
      - []
      - []
      - []
      - - coefficient: -145.00352586636512
          powers: {rudder: 1}
        - coefficient: 378.4431490703303
          powers: {alpha: 1, rudder: 1}
        - coefficient: -328.41959871217887
          powers: {alpha: 2, rudder: 1}
        - coefficient: 94.69494838301006
          powers: {alpha: 3, rudder: 1}
        - coefficient: 633.1801508618565
          powers: {beta: 2, rudder: 1}
        - coefficient: -1663.2510018439234
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1453.7521760955692
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -422.69548265905144
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 115.60608698456636
          powers: {rudder: 1}
        - coefficient: -191.96991799753144
          powers: {alpha: 1, rudder: 1}
        - coefficient: 79.73091279328025
          powers: {alpha: 2, rudder: 1}
        - coefficient: 62.70810955716966
          powers: {beta: 2, rudder: 1}
        - coefficient: -46.794961134763966
          powers: {alpha: 1, beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: CY_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 1.0223051184693188
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.7871537153882334
          powers: {beta: 3, rudder: 1}
      - - coefficient: 61.99804119806325
          powers: {beta: 1, rudder: 1}
        - coefficient: -154.26094245938876
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 94.86993038711654
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -220.88028548887138
          powers: {beta: 3, rudder: 1}
        - coefficient: 577.119245850479
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -369.0082987222281
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 209.31974357807977
          powers: {beta: 5, rudder: 1}
        - coefficient: -566.4528554043452
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 372.38455697406727
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: 4357.304626236564
          powers: {beta: 3, rudder: 1}
        - coefficient: -11560.138385300444
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 10370.169978796888
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -3154.2165689565823
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -459.77906993366537
          powers: {beta: 1, rudder: 1}
        - coefficient: 1084.6675733916718
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -876.5340808551414
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -4443.877404284103
          powers: {beta: 5, rudder: 1}
        - coefficient: 12215.422183727487
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -11330.442425588413
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 3552.1654745613205
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 247.60141117584072
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 1865.6747643559925
          powers: {beta: 3, rudder: 1}
        - coefficient: -310.3814802020497
          powers: {beta: 1, rudder: 1}
        - coefficient: 455.00518793628817
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -2414.129130795988
          powers: {beta: 5, rudder: 1}
        - coefficient: -161.9292239108069
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -2448.783344170055
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 755.7570200406261
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 3209.3842446048807
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1012.8026068270381
          powers: {alpha: 2, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: CY_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -1.0223051184693188
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.7871537153882334
          powers: {beta: 3, rudder: 1}
      - - coefficient: -61.99804119806325
          powers: {beta: 1, rudder: 1}
        - coefficient: 154.26094245938876
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -94.86993038711654
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 220.88028548887138
          powers: {beta: 3, rudder: 1}
        - coefficient: -577.119245850479
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 369.0082987222281
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -209.31974357807977
          powers: {beta: 5, rudder: 1}
        - coefficient: 566.4528554043452
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -372.38455697406727
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -4357.304626236564
          powers: {beta: 3, rudder: 1}
        - coefficient: 11560.138385300444
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -10370.169978796888
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 3154.2165689565823
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 459.77906993366537
          powers: {beta: 1, rudder: 1}
        - coefficient: -1084.6675733916718
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 876.5340808551414
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 4443.877404284103
          powers: {beta: 5, rudder: 1}
        - coefficient: -12215.422183727487
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 11330.442425588413
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -3552.1654745613205
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -247.60141117584072
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -1865.6747643559925
          powers: {beta: 3, rudder: 1}
        - coefficient: 310.3814802020497
          powers: {beta: 1, rudder: 1}
        - coefficient: -455.00518793628817
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 2414.129130795988
          powers: {beta: 5, rudder: 1}
        - coefficient: 161.9292239108069
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 2448.783344170055
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -755.7570200406261
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -3209.3842446048807
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 1012.8026068270381
          powers: {alpha: 2, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: polynomial
      name: CY_rudder+-30sat
      terms:
      - coefficient: -3.2578116418405996
        powers: {alpha: 7, rudder: 1}
      - coefficient: 9.731586993222587
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 7.600165766045659
        powers: {alpha: 6, rudder: 1}
      - coefficient: -22.196318420074864
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 0.2027849452893631
        powers: {rudder: 1}
      - coefficient: -4.426330341593881
        powers: {alpha: 5, rudder: 1}
      - coefficient: 12.542683685830447
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -0.17913329696295435
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.06422236724771431
        powers: {alpha: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.4759988869075444, 0.4759988869075444]
      scale: 1.0
    - kind: polynomial
      name: CY_rudder+-30pos
      terms:
      - coefficient: -151.5917120648864
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 24.967447964428846
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: -97.84017681910247
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: -27.82522014603687
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: 67.23161235888804
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -23.080764134248152
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -5.7945210552986275
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: 0.20248688239639867
        powers: {beta: 1, rudder: 1}
      - coefficient: 17.070404735935394
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: -0.22873736814214454
        powers: {beta: 3, rudder: 1}
      - coefficient: 96.18118306394028
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 105.76434791707081
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: 35.08476057707205
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: -40.51945107095089
        powers: {alpha: 3, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02379994434537722, 0.49979883125292157]
      scale: 1.0
    - kind: polynomial
      name: CY_rudder+-30neg
      terms:
      - coefficient: 151.5917120648864
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: -24.967447964428846
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: 97.84017681910247
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 27.82522014603687
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -67.23161235888804
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: 23.080764134248152
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 5.7945210552986275
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: -0.20248688239639867
        powers: {beta: 1, rudder: 1}
      - coefficient: -17.070404735935394
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: 0.22873736814214454
        powers: {beta: 3, rudder: 1}
      - coefficient: -96.18118306394028
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: -105.76434791707081
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -35.08476057707205
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 40.51945107095089
        powers: {alpha: 3, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: blended
      name: CY_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.9769572810229132
          powers: {p_hat: 1}
        - coefficient: -26.53078702287466
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -320.24781332589237
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -1535.4280379840359
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -2.382929787405374
          powers: {p_hat: 3}
        - coefficient: 42.00148593859683
          powers: {alpha: 1, p_hat: 3}
      - - coefficient: 2.4960544317659705
          powers: {p_hat: 1}
        - coefficient: -98.90232731528793
          powers: {alpha: 1, p_hat: 1}
      - - coefficient: 115.09277039565339
          powers: {p_hat: 1}
        - coefficient: -569.3463649122303
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 779.8722190513005
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: -4.988799787950485
          powers: {p_hat: 1}
      - - coefficient: 9.77332441618453
          powers: {p_hat: 1}
        - coefficient: -16.572433240283498
          powers: {alpha: 1, p_hat: 1}
      - - coefficient: 39.39439334561066
          powers: {p_hat: 1}
        - coefficient: -103.69062047934602
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 69.75516880682666
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: -51.136959550873435
          powers: {p_hat: 1}
        - coefficient: 131.4555551386021
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -1238.9992066579107
          powers: {p_hat: 3}
        - coefficient: 1339.2790960608845
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -95.71397666776974
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 14.097663698591536
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: 154.7076721298032
          powers: {p_hat: 1}
        - coefficient: -345.95718683495676
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 252.49164649698724
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -60.17541759210288
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -14074.227625765483
          powers: {p_hat: 3}
        - coefficient: 36772.66895930464
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -31946.132600511646
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 9265.299329757669
          powers: {alpha: 3, p_hat: 3}
      - - coefficient: 43710.53445357437
          powers: {p_hat: 3}
        - coefficient: -3.475161692849508
          powers: {p_hat: 1}
        - coefficient: 2.262715131739107
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -102058.43296905184
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -7.43077450369386
          powers: {p_hat: 2}
        - coefficient: 5.162407675364081
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 78968.52160087942
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -20208.33137318826
          powers: {alpha: 3, p_hat: 3}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      scale: 1.0
    - kind: polynomial
      name: CY_r_hat
      terms:
      - coefficient: 450.8362726947574
        powers: {alpha: 1, r_hat: 3}
      - coefficient: 26.0033849247916
        powers: {r_hat: 3}
      - coefficient: -401.9055298360842
        powers: {alpha: 5, r_hat: 1}
      - coefficient: -3.5182224432772737
        powers: {alpha: 1, r_hat: 1}
      - coefficient: 90.47077905797487
        powers: {alpha: 6, r_hat: 1}
      - coefficient: 104.97110602790615
        powers: {alpha: 2, r_hat: 1}
      - coefficient: 643.2392122935739
        powers: {alpha: 4, r_hat: 1}
      - coefficient: -434.1053743642125
        powers: {alpha: 3, r_hat: 1}
      - coefficient: 32411.121108304807
        powers: {alpha: 3, r_hat: 3}
      - coefficient: 0.3913110393521569
        powers: {r_hat: 1}
      - coefficient: -6290.327121343434
        powers: {alpha: 6, r_hat: 3}
      - coefficient: -46295.872078640845
        powers: {alpha: 4, r_hat: 3}
      - coefficient: 28353.788867717085
        powers: {alpha: 5, r_hat: 3}
      - coefficient: -8670.861006801206
        powers: {alpha: 2, r_hat: 3}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      scale: 1.0
    CZ:
    - kind: blended
      name: CZ_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -54.58445955972736
          powers: {beta: 4}
        - coefficient: -268.4687998691167
          powers: {alpha: 1, beta: 4}
        - coefficient: 39.361653561304585
          powers: {alpha: 2, beta: 4}
        - coefficient: 1.3274977855938597
          powers: {}
        - coefficient: -1.1184972687667876
          powers: {alpha: 1}
        - coefficient: -13.58352705029236
          powers: {beta: 2}
        - coefficient: -391.2240191368095
          powers: {alpha: 1, beta: 2}
        - coefficient: -2702.0151163571277
          powers: {alpha: 2, beta: 2}
        - coefficient: -5430.085458640679
          powers: {alpha: 3, beta: 2}
      - - coefficient: 3.0197042655431687
          powers: {}
        - coefficient: 83.92647926539665
          powers: {alpha: 1}
        - coefficient: 11.573019226745792
          powers: {beta: 2}
        - coefficient: 144.38896975856215
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.5107961653495842
          powers: {beta: 6}
        - coefficient: 301.013908717742
          powers: {alpha: 2}
        - coefficient: 2905.4455216277247
          powers: {alpha: 3}
        - coefficient: 51.85479816483512
          powers: {beta: 4}
        - coefficient: -693.2908958853513
          powers: {alpha: 1, beta: 4}
        - coefficient: -1881.218992428377
          powers: {alpha: 2, beta: 2}
        - coefficient: 11794.096676960815
          powers: {alpha: 3, beta: 2}
        - coefficient: 7.117610232147592
          powers: {alpha: 1, beta: 6}
        - coefficient: 5457.54191806752
          powers: {alpha: 2, beta: 4}
        - coefficient: -15627.743008751175
          powers: {alpha: 3, beta: 4}
      - - coefficient: -33.37119979495075
          powers: {}
        - coefficient: -13.821885653365117
          powers: {alpha: 1}
        - coefficient: -10.167162656219876
          powers: {beta: 2}
        - coefficient: 834.4411021812435
          powers: {alpha: 2}
        - coefficient: -65.03735383926968
          powers: {alpha: 1, beta: 2}
        - coefficient: -12.175109163510374
          powers: {alpha: 2, beta: 2}
        - coefficient: -33.67190502337023
          powers: {beta: 4}
        - coefficient: 71.24299434529831
          powers: {alpha: 1, beta: 4}
        - coefficient: -1171.6276515040672
          powers: {alpha: 3}
        - coefficient: 1027.4077046328719
          powers: {alpha: 2, beta: 4}
        - coefficient: -4.675799641707881
          powers: {beta: 6}
        - coefficient: 41.085120458825266
          powers: {alpha: 1, beta: 6}
        - coefficient: -77.15341123074829
          powers: {alpha: 2, beta: 6}
        - coefficient: 1300.8330867343366
          powers: {alpha: 3, beta: 2}
        - coefficient: -3330.332324211876
          powers: {alpha: 3, beta: 4}
      - - coefficient: -20.478459093894003
          powers: {}
        - coefficient: -3.3060143726926583
          powers: {alpha: 1}
        - coefficient: -4.152827144131369
          powers: {beta: 2}
        - coefficient: -12.046373513696038
          powers: {alpha: 1, beta: 2}
        - coefficient: -95.23350231315433
          powers: {alpha: 2, beta: 2}
        - coefficient: 229.0168629019707
          powers: {alpha: 2}
        - coefficient: -128.39304030879526
          powers: {alpha: 3}
        - coefficient: 382.2018131585187
          powers: {alpha: 3, beta: 2}
        - coefficient: 2.244941224337037
          powers: {beta: 4}
        - coefficient: 16.03030869041863
          powers: {alpha: 1, beta: 4}
        - coefficient: 41.747079849994996
          powers: {alpha: 2, beta: 4}
        - coefficient: -132.62018295571534
          powers: {alpha: 3, beta: 4}
        - coefficient: -11.935197294077001
          powers: {beta: 6}
        - coefficient: 81.11085891187814
          powers: {alpha: 1, beta: 6}
        - coefficient: -186.0529004240392
          powers: {alpha: 2, beta: 6}
        - coefficient: 146.36439418676483
          powers: {alpha: 3, beta: 6}
      - - coefficient: -26.513890133019284
          powers: {}
        - coefficient: 0.14023939142858047
          powers: {beta: 2}
        - coefficient: 27.770540895166878
          powers: {alpha: 1}
        - coefficient: -22.808327822623458
          powers: {alpha: 1, beta: 2}
        - coefficient: 41.76797137261749
          powers: {alpha: 2, beta: 2}
        - coefficient: 130.8825880252559
          powers: {alpha: 2}
        - coefficient: -187.27630849280425
          powers: {alpha: 3}
      - - coefficient: -10.071858520438447
          powers: {}
        - coefficient: 10.089766827743397
          powers: {beta: 2}
        - coefficient: 30.66709724097154
          powers: {alpha: 1}
        - coefficient: -34.43392958799535
          powers: {alpha: 1, beta: 2}
        - coefficient: -27.12335867256423
          powers: {alpha: 2}
        - coefficient: 32.479793415133635
          powers: {alpha: 2, beta: 2}
      - - coefficient: 1.2843563374435005
          powers: {}
        - coefficient: -6.626143604081537
          powers: {beta: 2}
        - coefficient: -5.582011440636114
          powers: {alpha: 1}
        - coefficient: 2.339242882070614
          powers: {alpha: 2}
        - coefficient: 17.982242570713016
          powers: {alpha: 1, beta: 2}
        - coefficient: -10.327044484998385
          powers: {alpha: 2, beta: 2}
      - - coefficient: 4.887955124008543
          powers: {}
        - coefficient: -9.373544188107568
          powers: {beta: 2}
        - coefficient: -14.720662131936693
          powers: {alpha: 1}
        - coefficient: 23.75871041219926
          powers: {alpha: 1, beta: 2}
        - coefficient: 9.596521585866297
          powers: {alpha: 2}
        - coefficient: -14.895288789824436
          powers: {alpha: 2, beta: 2}
        - coefficient: -1.5698530466977942
          powers: {alpha: 3}
        - coefficient: -1.7601564355821568
          powers: {beta: 1}
        - coefficient: 6.080186575147448
          powers: {alpha: 1, beta: 1}
        - coefficient: -6.985224764461677
          powers: {alpha: 2, beta: 1}
        - coefficient: 2.669402990173614
          powers: {alpha: 3, beta: 1}
        - coefficient: 1.5674061749660209
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.03349205907544559
          powers: {beta: 4}
        - coefficient: 0.023277958351340656
          powers: {beta: 6}
      - - coefficient: -4.591782092932597
          powers: {}
        - coefficient: 1.3365719809381509
          powers: {beta: 2}
        - coefficient: 6.551716043388842
          powers: {alpha: 1}
        - coefficient: 0.5760609798266815
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.0515639553883795
          powers: {alpha: 2, beta: 2}
        - coefficient: 2.049880453895829
          powers: {beta: 1}
        - coefficient: -5.933157053639147
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.08075740994400203
          powers: {alpha: 3, beta: 2}
        - coefficient: 5.482540388457297
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.6286039727917456
          powers: {alpha: 3, beta: 1}
        - coefficient: -4.892969625861174
          powers: {alpha: 2}
        - coefficient: 1.100874167438316
          powers: {alpha: 3}
        - coefficient: 0.0037879630764629554
          powers: {beta: 4}
        - coefficient: -0.008574064324241841
          powers: {alpha: 1, beta: 4}
      - - coefficient: -2.6873803672086605
          powers: {}
        - coefficient: -2.848019450038331
          powers: {beta: 2}
        - coefficient: 6.4569548544119355
          powers: {alpha: 1, beta: 2}
        - coefficient: 4.621459124458151
          powers: {alpha: 1}
        - coefficient: -5.192749653061539
          powers: {alpha: 2}
        - coefficient: 1.620552799723924
          powers: {alpha: 3}
        - coefficient: -0.9482660391714174
          powers: {beta: 1}
        - coefficient: -3.0382869713045357
          powers: {alpha: 2, beta: 2}
        - coefficient: 1.3879221280065233
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.48882851109436687
          powers: {alpha: 2, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: CZ_elevator-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 44.63162993044074
          powers: {elevator: 1}
        - coefficient: -1.0167924643779165
          powers: {beta: 6, elevator: 1}
        - coefficient: 358.3416576990487
          powers: {alpha: 1, elevator: 1}
        - coefficient: 867.1216735268368
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.156288794647758
          powers: {beta: 5, elevator: 1}
        - coefficient: -9.523655491022003
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -39.12469188358117
          powers: {elevator: 1}
        - coefficient: 465.4313972400008
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.853669040382633
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.2362408165805896
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.9039064765267327
          powers: {beta: 3, elevator: 1}
        - coefficient: -7.254951833901161
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -2450.6718286507803
          powers: {alpha: 2, elevator: 1}
        - coefficient: 6506.475955585773
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 12.507726571517866
          powers: {elevator: 1}
        - coefficient: 0.03710704440775559
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.03555551143530226
          powers: {beta: 4, elevator: 1}
        - coefficient: -138.80540619068398
          powers: {alpha: 1, elevator: 1}
        - coefficient: 325.019137294838
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.962426052580532
          powers: {elevator: 1}
        - coefficient: -1.2321022517655962
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.589121228986765
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -4.659801410198064
          powers: {elevator: 1}
        - coefficient: 30.07963102274866
          powers: {alpha: 1, elevator: 1}
        - coefficient: -47.406774642887385
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 7.011288822339352
          powers: {elevator: 1}
        - coefficient: -11.881079264788369
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.49802049512451635
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.9045537342653605
          powers: {beta: 4, elevator: 1}
      - - coefficient: 19.47437954359753
          powers: {elevator: 1}
        - coefficient: -49.701678277731425
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.31533704361027
          powers: {beta: 6, elevator: 1}
        - coefficient: 6.086423253807558
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.8111812217308285
          powers: {beta: 2, elevator: 1}
        - coefficient: 22.533646047075603
          powers: {beta: 4, elevator: 1}
        - coefficient: -60.329490673094675
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 38.172010543947785
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 31.53842107175876
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -14.921520012096728
          powers: {elevator: 1}
        - coefficient: -88.80810808421249
          powers: {beta: 4, elevator: 1}
        - coefficient: 33.834795938565826
          powers: {alpha: 1, elevator: 1}
        - coefficient: -23.768728707658695
          powers: {alpha: 2, elevator: 1}
        - coefficient: 198.05282579755945
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -130.20940401371791
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 16.91817451587239
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 4.44748807881333
          powers: {alpha: 3, elevator: 1}
        - coefficient: -3.7564708878133164
          powers: {beta: 1, elevator: 1}
        - coefficient: 13.176565807784593
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -15.371509545962192
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 5.96459783346493
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 38.28941833105832
          powers: {beta: 2, elevator: 1}
        - coefficient: -77.65878274085648
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 40.952155191828226
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 23.79670838552621
          powers: {elevator: 1}
        - coefficient: -44.50388490378357
          powers: {alpha: 1, elevator: 1}
        - coefficient: 17.788621604266314
          powers: {beta: 4, elevator: 1}
        - coefficient: -20.110399939628866
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -57.66445870694074
          powers: {beta: 2, elevator: 1}
        - coefficient: 20.739305469227556
          powers: {alpha: 2, elevator: 1}
        - coefficient: 104.19380457161019
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -46.504547140727524
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.625400317574069
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.5897891061849229
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: 44.30251607290671
          powers: {elevator: 1}
        - coefficient: -56.97973556136994
          powers: {beta: 4, elevator: 1}
        - coefficient: -108.0547073658116
          powers: {alpha: 1, elevator: 1}
        - coefficient: 202.27598080355972
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 81.9382336588962
          powers: {alpha: 2, elevator: 1}
        - coefficient: -18.869674257793204
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.17185216850079227
          powers: {beta: 1, elevator: 1}
        - coefficient: 13.912154753184792
          powers: {beta: 2, elevator: 1}
        - coefficient: -11.309864749449645
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -198.31115380570478
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 55.43338822284808
          powers: {alpha: 3, beta: 4, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: polynomial
      name: CZ_elevator-20
      terms:
      - coefficient: 17.917279689862454
        powers: {alpha: 7, elevator: 1}
      - coefficient: -104.51361229846663
        powers: {alpha: 5, beta: 4, elevator: 1}
      - coefficient: -79.61060514829995
        powers: {alpha: 4, elevator: 1}
      - coefficient: -0.2315677534193561
        powers: {elevator: 1}
      - coefficient: -75.64010681364645
        powers: {alpha: 6, elevator: 1}
      - coefficient: 0.13436709978464106
        powers: {beta: 5, elevator: 1}
      - coefficient: -41.517335229731934
        powers: {alpha: 7, beta: 2, elevator: 1}
      - coefficient: 0.8826139297418184
        powers: {beta: 4, elevator: 1}
      - coefficient: -0.09134689238917926
        powers: {alpha: 4, beta: 1, elevator: 1}
      - coefficient: 72.2412530505168
        powers: {alpha: 4, beta: 2, elevator: 1}
      - coefficient: 115.29051448254741
        powers: {alpha: 5, elevator: 1}
      - coefficient: -4.207029825601805
        powers: {alpha: 2, beta: 2, elevator: 1}
      - coefficient: -0.9478172490970865
        powers: {alpha: 1, elevator: 1}
      - coefficient: 23.488863847533775
        powers: {alpha: 3, elevator: 1}
      - coefficient: 27.049808112517365
        powers: {alpha: 6, beta: 4, elevator: 1}
      - coefficient: 133.56402185182498
        powers: {alpha: 4, beta: 4, elevator: 1}
      - coefficient: -49.158759088651706
        powers: {alpha: 3, beta: 4, elevator: 1}
      - coefficient: 152.32251698622056
        powers: {alpha: 6, beta: 2, elevator: 1}
      - coefficient: -181.46056224191625
        powers: {alpha: 5, beta: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: polynomial
      name: CZ_elevator-10
      terms:
      - coefficient: 45.8587788504413
        powers: {alpha: 4, elevator: 1}
      - coefficient: -9.552988919309223
        powers: {alpha: 7, elevator: 1}
      - coefficient: -14.358675742882488
        powers: {alpha: 3, elevator: 1}
      - coefficient: 245.82462174705753
        powers: {alpha: 6, beta: 4, elevator: 1}
      - coefficient: 0.27591303352742735
        powers: {alpha: 3, beta: 1, elevator: 1}
      - coefficient: -49.37977920711609
        powers: {alpha: 2, beta: 4, elevator: 1}
      - coefficient: 131.20626182317926
        powers: {alpha: 3, beta: 4, elevator: 1}
      - coefficient: -0.09852483959960948
        powers: {elevator: 1}
      - coefficient: 53.96006471647138
        powers: {alpha: 7, beta: 2, elevator: 1}
      - coefficient: -201.75130900204314
        powers: {alpha: 6, beta: 2, elevator: 1}
      - coefficient: 1.5278716741364666
        powers: {alpha: 2, elevator: 1}
      - coefficient: 0.1673240071068612
        powers: {beta: 1, elevator: 1}
      - coefficient: -0.3481723081753874
        powers: {alpha: 1, beta: 1, elevator: 1}
      - coefficient: 0.3630673615639196
        powers: {beta: 6, elevator: 1}
      - coefficient: -0.02971470679404575
        powers: {alpha: 7, beta: 3, elevator: 1}
      - coefficient: 41.595239823766285
        powers: {alpha: 6, elevator: 1}
      - coefficient: -65.28372237620955
        powers: {alpha: 5, elevator: 1}
      - coefficient: -65.21779016648489
        powers: {alpha: 7, beta: 4, elevator: 1}
      - coefficient: -267.1142478063919
        powers: {alpha: 5, beta: 4, elevator: 1}
      - coefficient: -110.58743017824797
        powers: {alpha: 3, beta: 2, elevator: 1}
      - coefficient: 217.37717509513303
        powers: {alpha: 5, beta: 2, elevator: 1}
      - coefficient: 42.76832431093009
        powers: {alpha: 2, beta: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: polynomial
      name: CZ_elevator+10
      terms:
      - coefficient: -23.94648323094866
        powers: {alpha: 2, beta: 2, elevator: 1}
      - coefficient: 2.802284300988551
        powers: {alpha: 7, elevator: 1}
      - coefficient: -2.783140680919419
        powers: {alpha: 2, elevator: 1}
      - coefficient: -0.9274487490433961
        powers: {alpha: 6, beta: 3, elevator: 1}
      - coefficient: -0.38411646447322756
        powers: {beta: 2, elevator: 1}
      - coefficient: -1.8722976913737253
        powers: {beta: 5, elevator: 1}
      - coefficient: -17.4686361057211
        powers: {alpha: 6, elevator: 1}
      - coefficient: -0.6375374835635721
        powers: {alpha: 1, elevator: 1}
      - coefficient: -15.060185563654626
        powers: {alpha: 7, beta: 2, elevator: 1}
      - coefficient: -3.1330639919941508
        powers: {alpha: 3, beta: 3, elevator: 1}
      - coefficient: 41.24063113776619
        powers: {alpha: 5, elevator: 1}
      - coefficient: -0.20963456952341736
        powers: {beta: 1, elevator: 1}
      - coefficient: 1.4444931730145054
        powers: {alpha: 2, beta: 1, elevator: 1}
      - coefficient: 6.0883022806514235
        powers: {alpha: 1, beta: 2, elevator: 1}
      - coefficient: 76.46569403622568
        powers: {alpha: 6, beta: 2, elevator: 1}
      - coefficient: 92.04065086550692
        powers: {alpha: 4, beta: 2, elevator: 1}
      - coefficient: 0.9692534170294248
        powers: {beta: 3, elevator: 1}
      - coefficient: -0.8685828105649316
        powers: {alpha: 3, beta: 1, elevator: 1}
      - coefficient: -0.3597198285955616
        powers: {alpha: 1, beta: 1, elevator: 1}
      - coefficient: 24.443856683638582
        powers: {alpha: 2, beta: 4, elevator: 1}
      - coefficient: -0.16439970042774918
        powers: {alpha: 7, beta: 5, elevator: 1}
      - coefficient: -7.632639147380266
        powers: {alpha: 1, beta: 4, elevator: 1}
      - coefficient: 0.6147029669575779
        powers: {beta: 4, elevator: 1}
      - coefficient: -15.473701271462849
        powers: {alpha: 3, beta: 4, elevator: 1}
      - coefficient: 2.7500684438192056
        powers: {alpha: 5, beta: 3, elevator: 1}
      - coefficient: 0.035202057191156405
        powers: {elevator: 1}
      - coefficient: 22.751826733995273
        powers: {alpha: 3, elevator: 1}
      - coefficient: -45.84360607545885
        powers: {alpha: 4, elevator: 1}
      - coefficient: -135.41280284933308
        powers: {alpha: 5, beta: 2, elevator: 1}
      - coefficient: 2.4537787679706105
        powers: {alpha: 1, beta: 5, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: polynomial
      name: CZ_elevator+20
      terms:
      - coefficient: -0.4788339342954199
        powers: {elevator: 1}
      - coefficient: 0.46748192356840634
        powers: {alpha: 1, elevator: 1}
      - coefficient: 0.09388808113961164
        powers: {alpha: 7, elevator: 1}
      - coefficient: 0.42870505837021344
        powers: {beta: 2, elevator: 1}
      - coefficient: -0.37033974562832617
        powers: {alpha: 3, beta: 2, elevator: 1}
      - coefficient: -9.9446186301482
        powers: {alpha: 7, beta: 6, elevator: 1}
      - coefficient: -12.287117684376042
        powers: {alpha: 4, beta: 6, elevator: 1}
      - coefficient: 20.603530356043876
        powers: {alpha: 6, beta: 6, elevator: 1}
      - coefficient: -0.12466432335743889
        powers: {alpha: 6, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: CZ_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -0.32857634344194253
          powers: {beta: 1, aileron: 1}
      - - coefficient: -2.0413566662356106
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.159363690916593
          powers: {beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: CZ_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.1221896034232753
          powers: {aileron: 1}
      - - coefficient: -0.06430965070303603
          powers: {aileron: 1}
      - - coefficient: -0.39391800097785074
          powers: {aileron: 1}
      - - coefficient: -0.06347888137106189
          powers: {aileron: 1}
      - - coefficient: -0.5729308973683483
          powers: {aileron: 1}
      - - coefficient: 140.72035523018116
          powers: {aileron: 1}
        - coefficient: -782.1406766439809
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1460.5650979066909
          powers: {alpha: 2, aileron: 1}
        - coefficient: -916.7838995275938
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 7.463035729471025
          powers: {aileron: 1}
        - coefficient: -8.421194386843418
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -1513.7150570281444
          powers: {beta: 6, aileron: 1}
        - coefficient: 4899.589667332182
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -5271.687926058563
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 1886.982870528716
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 0.3740519088790882
          powers: {aileron: 1}
      - - coefficient: 2.8967416609911725
          powers: {beta: 6, aileron: 1}
        - coefficient: 20.973710364985315
          powers: {beta: 4, aileron: 1}
        - coefficient: -32.84669188403698
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1.5152527583519246
          powers: {aileron: 1}
        - coefficient: -1.219399073732004
          powers: {alpha: 1, aileron: 1}
        - coefficient: -203.29352765485064
          powers: {beta: 2, aileron: 1}
        - coefficient: 441.9761293603479
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -300.4057556782216
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 64.06896404831339
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -20.678729696788636
          powers: {beta: 6, aileron: 1}
        - coefficient: 468.0346921765777
          powers: {beta: 2, aileron: 1}
        - coefficient: -808.4505733047204
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 443.5184015873665
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -74.96471335215625
          powers: {alpha: 3, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: CZ_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.1221896034232753
          powers: {aileron: 1}
      - - coefficient: 0.06430965070303603
          powers: {aileron: 1}
      - - coefficient: 0.39391800097785074
          powers: {aileron: 1}
      - - coefficient: 0.06347888137106189
          powers: {aileron: 1}
      - - coefficient: 0.5729308973683483
          powers: {aileron: 1}
      - - coefficient: -140.72035523018116
          powers: {aileron: 1}
        - coefficient: 782.1406766439809
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1460.5650979066909
          powers: {alpha: 2, aileron: 1}
        - coefficient: 916.7838995275938
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -7.463035729471025
          powers: {aileron: 1}
        - coefficient: 8.421194386843418
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 1513.7150570281444
          powers: {beta: 6, aileron: 1}
        - coefficient: -4899.589667332182
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 5271.687926058563
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -1886.982870528716
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -0.3740519088790882
          powers: {aileron: 1}
      - - coefficient: -2.8967416609911725
          powers: {beta: 6, aileron: 1}
        - coefficient: -20.973710364985315
          powers: {beta: 4, aileron: 1}
        - coefficient: 32.84669188403698
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1.5152527583519246
          powers: {aileron: 1}
        - coefficient: 1.219399073732004
          powers: {alpha: 1, aileron: 1}
        - coefficient: 203.29352765485064
          powers: {beta: 2, aileron: 1}
        - coefficient: -441.9761293603479
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 300.4057556782216
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -64.06896404831339
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 20.678729696788636
          powers: {beta: 6, aileron: 1}
        - coefficient: -468.0346921765777
          powers: {beta: 2, aileron: 1}
        - coefficient: 808.4505733047204
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -443.5184015873665
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 74.96471335215625
          powers: {alpha: 3, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: CZ_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 1.4544553385087635
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.596590066820044
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2.1842172939489415
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.1091180229910247
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 8.471764072252837
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.7113789446883303
          powers: {beta: 1, aileron: 1}
        - coefficient: -7.547150767808626
          powers: {beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3173325912716963, 0.3173325912716963]
      scale: 1.0
    - kind: blended
      name: CZ_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.07705062100969204
          powers: {aileron: 1}
      - - coefficient: 0.014478197556394875
          powers: {aileron: 1}
      - - coefficient: 0.11911110622051664
          powers: {aileron: 1}
      - - coefficient: 0.8800393164904782
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.846221973071289
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.4390581315726488
          powers: {beta: 2, aileron: 1}
      - - coefficient: -1.2555123245326645
          powers: {aileron: 1}
        - coefficient: 2.461648978804524
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -1.2108489451694138
          powers: {beta: 4, aileron: 1}
      - - coefficient: 108.66887282008167
          powers: {beta: 6, aileron: 1}
        - coefficient: -236.39987021859358
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 127.2061647201733
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.39067325497447003
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.05475110956858539
          powers: {aileron: 1}
      - - coefficient: -89.51969941316575
          powers: {beta: 6, aileron: 1}
        - coefficient: 73.20965719013674
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 791.442436072267
          powers: {beta: 4, aileron: 1}
        - coefficient: -1937.0346751362597
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1612.4861378818184
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -447.2054768705953
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -5.193135114625389
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.1288025847839421
          powers: {aileron: 1}
      - - coefficient: 144.42798017035145
          powers: {aileron: 1}
        - coefficient: -284.8389668447439
          powers: {alpha: 1, aileron: 1}
        - coefficient: 186.8672536564682
          powers: {alpha: 2, aileron: 1}
        - coefficient: -40.713806345564564
          powers: {alpha: 3, aileron: 1}
        - coefficient: 52.612662111054185
          powers: {beta: 2, aileron: 1}
        - coefficient: -484.6540843241553
          powers: {beta: 4, aileron: 1}
        - coefficient: 647.5300705971182
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -204.85762880905276
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -42.20732827728146
          powers: {alpha: 1, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: CZ_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.07705062100969204
          powers: {aileron: 1}
      - - coefficient: -0.014478197556394875
          powers: {aileron: 1}
      - - coefficient: -0.11911110622051664
          powers: {aileron: 1}
      - - coefficient: -0.8800393164904782
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.846221973071289
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.4390581315726488
          powers: {beta: 2, aileron: 1}
      - - coefficient: 1.2555123245326645
          powers: {aileron: 1}
        - coefficient: -2.461648978804524
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 1.2108489451694138
          powers: {beta: 4, aileron: 1}
      - - coefficient: -108.66887282008167
          powers: {beta: 6, aileron: 1}
        - coefficient: 236.39987021859358
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -127.2061647201733
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.39067325497447003
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.05475110956858539
          powers: {aileron: 1}
      - - coefficient: 89.51969941316575
          powers: {beta: 6, aileron: 1}
        - coefficient: -73.20965719013674
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -791.442436072267
          powers: {beta: 4, aileron: 1}
        - coefficient: 1937.0346751362597
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1612.4861378818184
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 447.2054768705953
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 5.193135114625389
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.1288025847839421
          powers: {aileron: 1}
      - - coefficient: -144.42798017035145
          powers: {aileron: 1}
        - coefficient: 284.8389668447439
          powers: {alpha: 1, aileron: 1}
        - coefficient: -186.8672536564682
          powers: {alpha: 2, aileron: 1}
        - coefficient: 40.713806345564564
          powers: {alpha: 3, aileron: 1}
        - coefficient: -52.612662111054185
          powers: {beta: 2, aileron: 1}
        - coefficient: 484.6540843241553
          powers: {beta: 4, aileron: 1}
        - coefficient: -647.5300705971182
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 204.85762880905276
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 42.20732827728146
          powers: {alpha: 1, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: blended
      name: CZ_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - - coefficient: 0.6236468771477663
          powers: {beta: 5, rudder: 1}
        - coefficient: -9.707070799934444
          powers: {alpha: 1, beta: 5, rudder: 1}
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 2780.0957348540487
          powers: {beta: 5, rudder: 1}
        - coefficient: -6580.371811018705
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 5194.1550725015095
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -1374.8473667320418
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -1025.307052112509
          powers: {beta: 3, rudder: 1}
        - coefficient: 2187.1638777271796
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -1524.6483489804941
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 66.12818431907765
          powers: {beta: 1, rudder: 1}
        - coefficient: -94.42686558262483
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 21.36203361804753
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 8.63424730791611
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 350.62869814627254
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: 30.243537402847206
          powers: {beta: 3, rudder: 1}
        - coefficient: -4.937439310089497
          powers: {beta: 1, rudder: 1}
        - coefficient: -35.00710784420423
          powers: {beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: CZ_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.022352661955195464
          powers: {rudder: 1}
        - coefficient: -2.062541516554085
          powers: {alpha: 1, rudder: 1}
        - coefficient: -24.33501346366652
          powers: {alpha: 2, rudder: 1}
      - []
      - - coefficient: -0.41770039016290816
          powers: {rudder: 1}
        - coefficient: 4.709476899925713
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -1.3487080662588178
          powers: {rudder: 1}
      - - coefficient: 19.54999445114005
          powers: {rudder: 1}
        - coefficient: -87.8937828178768
          powers: {alpha: 1, rudder: 1}
        - coefficient: 103.49904599481833
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -4.18901851357553
          powers: {rudder: 1}
        - coefficient: 6.2184338792577964
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.13433169092360028
          powers: {rudder: 1}
      - - coefficient: 0.12790597862543898
          powers: {rudder: 1}
      - - coefficient: 86.36116551270098
          powers: {rudder: 1}
        - coefficient: -207.5800458493881
          powers: {alpha: 1, rudder: 1}
        - coefficient: 165.95086993400722
          powers: {alpha: 2, rudder: 1}
        - coefficient: -43.946180655032435
          powers: {alpha: 3, rudder: 1}
      - - coefficient: 6.143337121126478
          powers: {rudder: 1}
        - coefficient: -13.284427372245611
          powers: {alpha: 1, rudder: 1}
        - coefficient: 6.993968351375008
          powers: {alpha: 2, rudder: 1}
        - coefficient: 8.772219962933535
          powers: {beta: 4, rudder: 1}
        - coefficient: -3.774633077658201
          powers: {beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: CZ_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.022352661955195464
          powers: {rudder: 1}
        - coefficient: 2.062541516554085
          powers: {alpha: 1, rudder: 1}
        - coefficient: 24.33501346366652
          powers: {alpha: 2, rudder: 1}
      - []
      - - coefficient: 0.41770039016290816
          powers: {rudder: 1}
        - coefficient: -4.709476899925713
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 1.3487080662588178
          powers: {rudder: 1}
      - - coefficient: -19.54999445114005
          powers: {rudder: 1}
        - coefficient: 87.8937828178768
          powers: {alpha: 1, rudder: 1}
        - coefficient: -103.49904599481833
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 4.18901851357553
          powers: {rudder: 1}
        - coefficient: -6.2184338792577964
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.13433169092360028
          powers: {rudder: 1}
      - - coefficient: -0.12790597862543898
          powers: {rudder: 1}
      - - coefficient: -86.36116551270098
          powers: {rudder: 1}
        - coefficient: 207.5800458493881
          powers: {alpha: 1, rudder: 1}
        - coefficient: -165.95086993400722
          powers: {alpha: 2, rudder: 1}
        - coefficient: 43.946180655032435
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -6.143337121126478
          powers: {rudder: 1}
        - coefficient: 13.284427372245611
          powers: {alpha: 1, rudder: 1}
        - coefficient: -6.993968351375008
          powers: {alpha: 2, rudder: 1}
        - coefficient: -8.772219962933535
          powers: {beta: 4, rudder: 1}
        - coefficient: 3.774633077658201
          powers: {beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: CZ_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - - coefficient: -0.1868366067236938
          powers: {beta: 3, rudder: 1}
      - []
      - []
      - - coefficient: 0.05940074989917488
          powers: {beta: 1, rudder: 1}
      - []
      - []
      - []
      - - coefficient: -112.01807306230936
          powers: {beta: 5, rudder: 1}
        - coefficient: 173.40472550716035
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -64.58266861790477
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -23.45184786630579
          powers: {beta: 1, rudder: 1}
        - coefficient: 37.91572936021252
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -14.917599410531095
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 104.15699873417505
          powers: {beta: 3, rudder: 1}
        - coefficient: -164.1969367900396
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 62.54583197325352
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: 7.530047077487546
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.7988727907283706
          powers: {beta: 1, rudder: 1}
        - coefficient: -7.923232351506001
          powers: {beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.4759988869075444, 0.4759988869075444]
      scale: 1.0
    - kind: blended
      name: CZ_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.015966872679100547
          powers: {rudder: 1}
        - coefficient: 0.23903409433908984
          powers: {alpha: 1, rudder: 1}
      - []
      - - coefficient: 0.08248213625939675
          powers: {rudder: 1}
        - coefficient: -0.5037575672888902
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.002166841534057948
          powers: {rudder: 1}
      - []
      - - coefficient: -0.7313317085150692
          powers: {rudder: 1}
        - coefficient: 2.712109783736072
          powers: {alpha: 1, rudder: 1}
        - coefficient: -2.470039981236794
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.006159142794091896
          powers: {rudder: 1}
      - - coefficient: -0.03133175186324799
          powers: {rudder: 1}
      - []
      - - coefficient: -2.5918688753907273
          powers: {beta: 6, rudder: 1}
        - coefficient: -3.0671480801774447
          powers: {beta: 2, rudder: 1}
        - coefficient: 2.455696679389843
          powers: {alpha: 1, beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02379994434537722, 0.49979883125292157]
      scale: 1.0
    - kind: blended
      name: CZ_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.015966872679100547
          powers: {rudder: 1}
        - coefficient: -0.23903409433908984
          powers: {alpha: 1, rudder: 1}
      - []
      - - coefficient: -0.08248213625939675
          powers: {rudder: 1}
        - coefficient: 0.5037575672888902
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.002166841534057948
          powers: {rudder: 1}
      - []
      - - coefficient: 0.7313317085150692
          powers: {rudder: 1}
        - coefficient: -2.712109783736072
          powers: {alpha: 1, rudder: 1}
        - coefficient: 2.470039981236794
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.006159142794091896
          powers: {rudder: 1}
      - - coefficient: 0.03133175186324799
          powers: {rudder: 1}
      - []
      - - coefficient: 2.5918688753907273
          powers: {beta: 6, rudder: 1}
        - coefficient: 3.0671480801774447
          powers: {beta: 2, rudder: 1}
        - coefficient: -2.455696679389843
          powers: {alpha: 1, beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: blended
      name: CZ_q_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 2209.2519208051963
          powers: {q_hat: 1}
        - coefficient: 902.2145442149855
          powers: {q_hat: 2}
        - coefficient: 22986.111277052172
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 86875.72153301173
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 108591.75941361877
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -1915.2844373417195
          powers: {q_hat: 1}
        - coefficient: 18158.106595385023
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2827.313773385341
          powers: {q_hat: 2}
        - coefficient: -84345.55746957133
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 18870.971136116983
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 102270.39985123982
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: 182.09576641395697
          powers: {q_hat: 1}
        - coefficient: 4895.109050173734
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -25692.322086622436
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -8332.277791775972
          powers: {q_hat: 2}
        - coefficient: 26248.70197554081
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: 699.1407721760414
          powers: {q_hat: 1}
        - coefficient: -839.6469748246884
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -943.8236350854011
          powers: {q_hat: 1}
        - coefficient: -21561.5940059161
          powers: {q_hat: 2}
        - coefficient: 131578.55449095924
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -218466.1415441296
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 2870.129903591035
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -1837.3952502130583
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -900.6030663292605
          powers: {q_hat: 1}
        - coefficient: 82075.9851334193
          powers: {q_hat: 2}
        - coefficient: -218695.51712646606
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 151263.43984387853
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 2583.1772308321606
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -1956.4231628974749
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -17.683595011063748
          powers: {q_hat: 1}
        - coefficient: 1418.1532863558762
          powers: {q_hat: 2}
        - coefficient: -24.58755509121027
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -39.798337109721025
          powers: {q_hat: 1}
        - coefficient: 1119.6452266204108
          powers: {q_hat: 2}
      - - coefficient: -39.84250375443184
          powers: {q_hat: 1}
        - coefficient: 1147.19361429521
          powers: {q_hat: 2}
      - - coefficient: -39.83761149645947
          powers: {q_hat: 1}
        - coefficient: 1143.2085666199287
          powers: {q_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
    Cl:
    - kind: blended
      name: Cl_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.49994845934116794
          powers: {beta: 1}
        - coefficient: 0.06315272090697509
          powers: {beta: 3}
        - coefficient: 1.889553613387721
          powers: {alpha: 1, beta: 1}
      - - coefficient: 0.1460262975610459
          powers: {beta: 1}
        - coefficient: 4.504654737305656
          powers: {beta: 3}
        - coefficient: 56.31440694372671
          powers: {alpha: 1, beta: 3}
        - coefficient: 23.179197460344003
          powers: {alpha: 1, beta: 1}
        - coefficient: 44.68538980350829
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.7443818452147257
          powers: {beta: 5}
        - coefficient: -25.725757252993162
          powers: {alpha: 1, beta: 5}
        - coefficient: -100.96041807134637
          powers: {alpha: 2, beta: 5}
        - coefficient: 281.9447441406691
          powers: {alpha: 2, beta: 3}
        - coefficient: 977.2147557410888
          powers: {alpha: 3, beta: 1}
        - coefficient: 292.39358317751186
          powers: {alpha: 3, beta: 5}
      - - coefficient: -6.44376461572588
          powers: {beta: 1}
        - coefficient: -12.206432469615399
          powers: {alpha: 1, beta: 1}
        - coefficient: -34.87470066687585
          powers: {beta: 3}
        - coefficient: 87.45956890286251
          powers: {alpha: 1, beta: 3}
        - coefficient: 139.92164112815092
          powers: {alpha: 2, beta: 1}
        - coefficient: 13.75202097827642
          powers: {beta: 5}
        - coefficient: -30.338966594993753
          powers: {alpha: 1, beta: 5}
        - coefficient: -511.4861566535315
          powers: {alpha: 2, beta: 5}
        - coefficient: 704.9789177091815
          powers: {alpha: 2, beta: 3}
        - coefficient: 185.0109053234647
          powers: {alpha: 3, beta: 1}
        - coefficient: -3550.5248846744826
          powers: {alpha: 3, beta: 3}
        - coefficient: 1528.8759653371098
          powers: {alpha: 3, beta: 5}
        - coefficient: -3.7436688659201845e-14
          powers: {beta: 4}
        - coefficient: 7.322940740853503e-14
          powers: {beta: 6}
      - - coefficient: -5.740828777887616
          powers: {beta: 1}
        - coefficient: 10.14778847956253
          powers: {beta: 5}
        - coefficient: -5.263301985358699
          powers: {alpha: 1, beta: 1}
        - coefficient: 5.744696409692918
          powers: {alpha: 2, beta: 1}
        - coefficient: 8.010614532024112
          powers: {beta: 3}
        - coefficient: 40.859934808645136
          powers: {alpha: 1, beta: 3}
        - coefficient: -4.00878625712324
          powers: {alpha: 1, beta: 5}
        - coefficient: -121.07879940220839
          powers: {alpha: 2, beta: 5}
        - coefficient: -114.56782649334038
          powers: {alpha: 3, beta: 5}
        - coefficient: 110.20055689150963
          powers: {alpha: 3, beta: 1}
        - coefficient: 130.42629513442998
          powers: {alpha: 2, beta: 3}
        - coefficient: -529.8138208402395
          powers: {alpha: 3, beta: 3}
        - coefficient: -3.2395622479832104e-14
          powers: {beta: 4}
        - coefficient: 1.508236467852365e-14
          powers: {beta: 2}
      - - coefficient: -5.761071940018271
          powers: {beta: 3}
        - coefficient: 22.057414026326047
          powers: {beta: 5}
        - coefficient: -16.369363468970715
          powers: {alpha: 1, beta: 5}
        - coefficient: -37.63420787781403
          powers: {alpha: 2, beta: 5}
        - coefficient: -44.28355468972536
          powers: {alpha: 3, beta: 5}
        - coefficient: -3.418858374473161
          powers: {beta: 1}
        - coefficient: 1.559964744989877
          powers: {alpha: 1, beta: 1}
        - coefficient: 8.789841945913457
          powers: {alpha: 2, beta: 1}
        - coefficient: 18.68442940915069
          powers: {alpha: 1, beta: 3}
        - coefficient: 13.899581687018921
          powers: {alpha: 2, beta: 3}
        - coefficient: -47.50986071673155
          powers: {alpha: 3, beta: 3}
      - - coefficient: -2.124560210450038
          powers: {beta: 1}
        - coefficient: 6.375794690309821
          powers: {alpha: 1, beta: 1}
        - coefficient: -2.1836333383481157
          powers: {beta: 3}
        - coefficient: -10.236477948616834
          powers: {alpha: 1, beta: 3}
        - coefficient: 23.265932454677884
          powers: {beta: 5}
        - coefficient: -6.747557452133865
          powers: {alpha: 2, beta: 1}
        - coefficient: 2.314558418869543
          powers: {alpha: 3, beta: 1}
        - coefficient: -16.00308984302707
          powers: {alpha: 1, beta: 5}
        - coefficient: -98.95792011826524
          powers: {alpha: 2, beta: 5}
        - coefficient: 111.08457677696661
          powers: {alpha: 3, beta: 5}
        - coefficient: 49.05937956356978
          powers: {alpha: 2, beta: 3}
        - coefficient: -44.535053366147075
          powers: {alpha: 3, beta: 3}
      - - coefficient: 0.9477415610926714
          powers: {beta: 1}
        - coefficient: -2.5199389696386736
          powers: {alpha: 1, beta: 1}
        - coefficient: -1.3271531479829715
          powers: {beta: 3}
        - coefficient: 3.487499560274374
          powers: {alpha: 1, beta: 3}
        - coefficient: 1.3264537117467134
          powers: {alpha: 2, beta: 1}
        - coefficient: -2.2146209459329063
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.6216663371662321
          powers: {beta: 5}
        - coefficient: 0.6465169458450699
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.14247099669970772
          powers: {alpha: 3, beta: 1}
      - - coefficient: -0.1349438154454853
          powers: {beta: 1}
        - coefficient: -0.028076179994175648
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.13696059413721842
          powers: {beta: 1}
        - coefficient: -0.028855278547830963
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.17578605204626807
          powers: {beta: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: Cl_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.02790899883721405
          powers: {aileron: 1}
      - - coefficient: -0.028705183884207286
          powers: {aileron: 1}
        - coefficient: 0.32308505071151467
          powers: {alpha: 1, aileron: 1}
      - []
      - []
      - []
      - []
      - - coefficient: 0.046199827996917624
          powers: {beta: 2, aileron: 1}
      - - coefficient: -17.54729742384193
          powers: {beta: 2, aileron: 1}
        - coefficient: 55.643866448044015
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -57.98294949540189
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 19.842300544855085
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.15081666076513398
          powers: {aileron: 1}
        - coefficient: 0.16500626813794544
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 2.6232518491088004
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.3748330226468197
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.7252769149129428
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.9221836127239325
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.06365515139910247
          powers: {aileron: 1}
        - coefficient: -0.0006075106760369195
          powers: {alpha: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: Cl_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 1.632972920724304
          powers: {beta: 5, aileron: 1}
        - coefficient: 21.388591720497434
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.23259413918356472
          powers: {beta: 3, aileron: 1}
        - coefficient: -2.453907242896524
          powers: {beta: 5, aileron: 1}
        - coefficient: 24.146318478025158
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.7480660567219446
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.8646054771228745
          powers: {beta: 1, aileron: 1}
        - coefficient: 6.528452200298732
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -10.313906069000815
          powers: {beta: 1, aileron: 1}
        - coefficient: 27.27160235527301
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -37.13346089749463
          powers: {beta: 1, aileron: 1}
        - coefficient: 67.47665395865813
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 83.20615292523614
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -163.4333928232523
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 17.315724203795092
          powers: {beta: 1, aileron: 1}
        - coefficient: -3.8920063056879797
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -59.921949962127464
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 47.117034054934315
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -18.51574656172025
          powers: {beta: 1, aileron: 1}
        - coefficient: 66.01940315505131
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -78.58613045830158
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 31.218171606815233
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 353.49733922438776
          powers: {beta: 3, aileron: 1}
        - coefficient: -1035.713743261722
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1015.5480750670108
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -334.929681130521
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 22.971226820085977
          powers: {beta: 5, aileron: 1}
        - coefficient: -187.3858507093303
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 303.1967936881693
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -136.8182588455639
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 46.94785268045873
          powers: {beta: 1, aileron: 1}
        - coefficient: -108.38585545517164
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 43.52244104906581
          powers: {beta: 3, aileron: 1}
        - coefficient: -39.61458532255282
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 73.34991740411846
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -12.013257302202046
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -118.75129327939521
          powers: {beta: 5, aileron: 1}
        - coefficient: 169.60362350311263
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -56.33251691364019
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -34.922539090774244
          powers: {beta: 1, aileron: 1}
        - coefficient: 47.75901347225248
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -14.288372900632366
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 52.548515214956595
          powers: {beta: 3, aileron: 1}
        - coefficient: -159.44053869083288
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 120.21595720851766
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -25.35320444122879
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 80.7321990293475
          powers: {beta: 5, aileron: 1}
        - coefficient: -56.98735294592077
          powers: {alpha: 1, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: Cl_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -1.632972920724304
          powers: {beta: 5, aileron: 1}
        - coefficient: -21.388591720497434
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.23259413918356472
          powers: {beta: 3, aileron: 1}
        - coefficient: 2.453907242896524
          powers: {beta: 5, aileron: 1}
        - coefficient: -24.146318478025158
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.7480660567219446
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.8646054771228745
          powers: {beta: 1, aileron: 1}
        - coefficient: -6.528452200298732
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 10.313906069000815
          powers: {beta: 1, aileron: 1}
        - coefficient: -27.27160235527301
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 37.13346089749463
          powers: {beta: 1, aileron: 1}
        - coefficient: -67.47665395865813
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -83.20615292523614
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 163.4333928232523
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -17.315724203795092
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.8920063056879797
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 59.921949962127464
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -47.117034054934315
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 18.51574656172025
          powers: {beta: 1, aileron: 1}
        - coefficient: -66.01940315505131
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 78.58613045830158
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -31.218171606815233
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -353.49733922438776
          powers: {beta: 3, aileron: 1}
        - coefficient: 1035.713743261722
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1015.5480750670108
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 334.929681130521
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -22.971226820085977
          powers: {beta: 5, aileron: 1}
        - coefficient: 187.3858507093303
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -303.1967936881693
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 136.8182588455639
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -46.94785268045873
          powers: {beta: 1, aileron: 1}
        - coefficient: 108.38585545517164
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -43.52244104906581
          powers: {beta: 3, aileron: 1}
        - coefficient: 39.61458532255282
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -73.34991740411846
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 12.013257302202046
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 118.75129327939521
          powers: {beta: 5, aileron: 1}
        - coefficient: -169.60362350311263
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 56.33251691364019
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 34.922539090774244
          powers: {beta: 1, aileron: 1}
        - coefficient: -47.75901347225248
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 14.288372900632366
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -52.548515214956595
          powers: {beta: 3, aileron: 1}
        - coefficient: 159.44053869083288
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -120.21595720851766
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 25.35320444122879
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -80.7321990293475
          powers: {beta: 5, aileron: 1}
        - coefficient: 56.98735294592077
          powers: {alpha: 1, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: Cl_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.7450934157616134
          powers: {aileron: 1}
        - coefficient: -3.468446229777549
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.0556575528747959
          powers: {beta: 2, aileron: 1}
      - - coefficient: 1.481352973077212
          powers: {aileron: 1}
        - coefficient: 5.780537784279664
          powers: {alpha: 1, aileron: 1}
        - coefficient: 156.33827086189086
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.002946535911557875
          powers: {beta: 2, aileron: 1}
      - - coefficient: -7.708940233950305
          powers: {aileron: 1}
        - coefficient: 4.571927090332514
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.08681281931503954
          powers: {beta: 2, aileron: 1}
        - coefficient: 247.48621635172125
          powers: {alpha: 2, aileron: 1}
        - coefficient: -719.1826709089592
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -5.674111378609188
          powers: {aileron: 1}
        - coefficient: -0.024450344432181532
          powers: {beta: 2, aileron: 1}
        - coefficient: 16.131593742818392
          powers: {alpha: 1, aileron: 1}
        - coefficient: 98.36108062207006
          powers: {alpha: 2, aileron: 1}
        - coefficient: -274.1913694933149
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -4.439168783152282
          powers: {aileron: 1}
        - coefficient: 0.09618645928134775
          powers: {beta: 2, aileron: 1}
        - coefficient: 31.100558218044434
          powers: {alpha: 1, aileron: 1}
        - coefficient: -43.571587120231186
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 1.5131848132983483
          powers: {aileron: 1}
        - coefficient: 0.09604390498346309
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.195069582168113
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.15086669344332979
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.003967699495660046
          powers: {aileron: 1}
        - coefficient: -0.02190570910837183
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.04543965859278147
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.02224140867720673
          powers: {aileron: 1}
        - coefficient: -2.2023436316920417
          powers: {beta: 2, aileron: 1}
        - coefficient: 4.370826608714126
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.1297478035660182
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -1.7961856740409612
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.4387210708058813
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.025197522836325835
          powers: {aileron: 1}
        - coefficient: 0.13980601387182534
          powers: {beta: 2, aileron: 1}
      - - coefficient: 1.8890777403310766
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.053226359502792066
          powers: {aileron: 1}
        - coefficient: -6.036240360134081
          powers: {beta: 6, aileron: 1}
        - coefficient: 2.7145075031339374
          powers: {alpha: 1, beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3173325912716963, 0.3173325912716963]
      scale: 1.0
    - kind: blended
      name: Cl_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.4918350774125244
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.724449905578174
          powers: {beta: 5, aileron: 1}
        - coefficient: 16.3622952087602
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 6.209652015635158
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 21.399365753629027
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -1.621493280064794
          powers: {beta: 5, aileron: 1}
        - coefficient: 55.64342134245472
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.20997975809826605
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.9078708337759975
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -225.93108300783
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -7.157158955352822
          powers: {beta: 5, aileron: 1}
        - coefficient: 163.18770618875908
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1.149788183507502
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.582383169683629
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -0.5324969047672814
          powers: {beta: 1, aileron: 1}
        - coefficient: -149.84148270052006
          powers: {beta: 5, aileron: 1}
        - coefficient: 438.9372108116225
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1175.6087798799858
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -4768.09983343127
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -22.15202327079912
          powers: {beta: 3, aileron: 1}
        - coefficient: 366.3032189706256
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1915.774210543911
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 3710.074017412371
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 1.9333282625827322
          powers: {beta: 1, aileron: 1}
        - coefficient: -4.243932829614214
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 6.674830522370698
          powers: {beta: 5, aileron: 1}
        - coefficient: 399.68099590615606
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -780.3918672619477
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -30.845135756216887
          powers: {beta: 3, aileron: 1}
        - coefficient: -143.80982116594492
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 381.99803611678294
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 0.9233050079205101
          powers: {beta: 1, aileron: 1}
        - coefficient: -1.45909744723708
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -24.860019658838905
          powers: {beta: 3, aileron: 1}
        - coefficient: 37.203717806141434
          powers: {beta: 5, aileron: 1}
        - coefficient: -52.39880461784382
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 36.06901672892298
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -2.495851928746804
          powers: {beta: 3, aileron: 1}
        - coefficient: 3.4215630141575786
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 19.160836687322902
          powers: {beta: 1, aileron: 1}
        - coefficient: -63.19820887907276
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 67.93259617648461
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -23.837789039496563
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -39.61470684480525
          powers: {beta: 3, aileron: 1}
        - coefficient: 123.50820791078755
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -123.72954815657899
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 39.91535926931274
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -19.294753481199226
          powers: {beta: 5, aileron: 1}
        - coefficient: 37.210247899385195
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -18.203247327701785
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -80.28449055331265
          powers: {beta: 1, aileron: 1}
        - coefficient: 187.24248000217838
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 17.29222243102713
          powers: {beta: 5, aileron: 1}
        - coefficient: 162.98886731308886
          powers: {beta: 3, aileron: 1}
        - coefficient: -396.47472745847
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 309.63006194491334
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -140.2181902335033
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 32.90000594713585
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -14.925219591906163
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -76.44230288068941
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 15.565975679039141
          powers: {beta: 1, aileron: 1}
        - coefficient: -27.30237443587554
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -145.73921783542593
          powers: {beta: 5, aileron: 1}
        - coefficient: 11.209304687741486
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 149.78851231349716
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -29.702006268193212
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 66.40358681236523
          powers: {beta: 3, aileron: 1}
        - coefficient: -49.87640649439948
          powers: {alpha: 1, beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: Cl_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.4918350774125244
          powers: {beta: 1, aileron: 1}
        - coefficient: -3.724449905578174
          powers: {beta: 5, aileron: 1}
        - coefficient: -16.3622952087602
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -6.209652015635158
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -21.399365753629027
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 1.621493280064794
          powers: {beta: 5, aileron: 1}
        - coefficient: -55.64342134245472
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.20997975809826605
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.9078708337759975
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 225.93108300783
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 7.157158955352822
          powers: {beta: 5, aileron: 1}
        - coefficient: -163.18770618875908
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1.149788183507502
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.582383169683629
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.5324969047672814
          powers: {beta: 1, aileron: 1}
        - coefficient: 149.84148270052006
          powers: {beta: 5, aileron: 1}
        - coefficient: -438.9372108116225
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1175.6087798799858
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 4768.09983343127
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 22.15202327079912
          powers: {beta: 3, aileron: 1}
        - coefficient: -366.3032189706256
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1915.774210543911
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -3710.074017412371
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -1.9333282625827322
          powers: {beta: 1, aileron: 1}
        - coefficient: 4.243932829614214
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -6.674830522370698
          powers: {beta: 5, aileron: 1}
        - coefficient: -399.68099590615606
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 780.3918672619477
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 30.845135756216887
          powers: {beta: 3, aileron: 1}
        - coefficient: 143.80982116594492
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -381.99803611678294
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -0.9233050079205101
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.45909744723708
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 24.860019658838905
          powers: {beta: 3, aileron: 1}
        - coefficient: -37.203717806141434
          powers: {beta: 5, aileron: 1}
        - coefficient: 52.39880461784382
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -36.06901672892298
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 2.495851928746804
          powers: {beta: 3, aileron: 1}
        - coefficient: -3.4215630141575786
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -19.160836687322902
          powers: {beta: 1, aileron: 1}
        - coefficient: 63.19820887907276
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -67.93259617648461
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 23.837789039496563
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 39.61470684480525
          powers: {beta: 3, aileron: 1}
        - coefficient: -123.50820791078755
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 123.72954815657899
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -39.91535926931274
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 19.294753481199226
          powers: {beta: 5, aileron: 1}
        - coefficient: -37.210247899385195
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 18.203247327701785
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 80.28449055331265
          powers: {beta: 1, aileron: 1}
        - coefficient: -187.24248000217838
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -17.29222243102713
          powers: {beta: 5, aileron: 1}
        - coefficient: -162.98886731308886
          powers: {beta: 3, aileron: 1}
        - coefficient: 396.47472745847
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -309.63006194491334
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 140.2181902335033
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -32.90000594713585
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 14.925219591906163
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 76.44230288068941
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -15.565975679039141
          powers: {beta: 1, aileron: 1}
        - coefficient: 27.30237443587554
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 145.73921783542593
          powers: {beta: 5, aileron: 1}
        - coefficient: -11.209304687741486
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -149.78851231349716
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 29.702006268193212
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -66.40358681236523
          powers: {beta: 3, aileron: 1}
        - coefficient: 49.87640649439948
          powers: {alpha: 1, beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder+-10sat
      terms:
      - coefficient: 7.878708999370664
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: -17.88262750759873
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -0.3967439806241109
        powers: {alpha: 7, rudder: 1}
      - coefficient: 0.6945961012484266
        powers: {alpha: 6, rudder: 1}
      - coefficient: -10.200070894786155
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: -13.16971286497621
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -0.29850606638892985
        powers: {alpha: 4, rudder: 1}
      - coefficient: 9.920597594444729
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 23.409788455908274
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.009142331595031208
        powers: {rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder+-10pos
      terms:
      - coefficient: -3.185717126359313
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: 0.2832708378765064
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 3.9163768795563483
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 3.5730224284166687
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -0.35846267629800016
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: -4.392253816249992
        powers: {alpha: 6, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder+-10neg
      terms:
      - coefficient: 3.185717126359313
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -0.2832708378765064
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -3.9163768795563483
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: -3.5730224284166687
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 0.35846267629800016
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 4.392253816249992
        powers: {alpha: 6, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder+-30sat
      terms:
      - coefficient: 1.6278341985855431
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 0.01609104860093833
        powers: {rudder: 1}
      - coefficient: -2.621717533758326
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: -0.03561769833966241
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.14614310637894906
        powers: {alpha: 7, rudder: 1}
      - coefficient: -0.2649383521442628
        powers: {alpha: 6, rudder: 1}
      - coefficient: -1.5858724330277318
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 2.7697766478950645
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -0.03290548363074731
        powers: {beta: 4, rudder: 1}
      - coefficient: -1.1238065200791063
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 0.946419968127838
        powers: {alpha: 3, beta: 4, rudder: 1}
      - coefficient: 0.1374765748159286
        powers: {alpha: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.4759988869075444, 0.4759988869075444]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder+-30pos
      terms:
      - coefficient: -0.005776214535873882
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 4.655280340029907
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -0.7590291693984317
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -1.8008653357205164
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: -2.68879658480635
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 0.6661779107558798
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: 0.01085512547944411
        powers: {beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02379994434537722, 0.49979883125292157]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder+-30neg
      terms:
      - coefficient: 0.005776214535873882
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -4.655280340029907
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: 0.7590291693984317
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 1.8008653357205164
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: 2.68879658480635
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: -0.6661779107558798
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -0.01085512547944411
        powers: {beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: blended
      name: Cl_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.9378690020544658
          powers: {p_hat: 1}
      - - coefficient: 3.963138028758572
          powers: {p_hat: 1}
        - coefficient: 65.15765755965613
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 580.5005248879221
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: -30.82036812269679
          powers: {p_hat: 1}
        - coefficient: -100.68850172799077
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 2126.4688110172137
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -6481.604659962844
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -0.23407521146300828
          powers: {p_hat: 3}
        - coefficient: 7.534201279103745
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -61.233651327026685
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 142.4855237257908
          powers: {alpha: 3, p_hat: 3}
      - - coefficient: -29.377604650526184
          powers: {p_hat: 1}
        - coefficient: 149.03284501132796
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 566.3214734622197
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -1811.3912813259726
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -23.09276386485388
          powers: {p_hat: 1}
        - coefficient: 62.91616370859744
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 226.53024110515452
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -535.6067778086773
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: 20.686221482680615
          powers: {p_hat: 1}
        - coefficient: -1.9670641543820253
          powers: {p_hat: 2}
        - coefficient: -30.790255786150023
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -71.3339835578818
          powers: {p_hat: 3}
        - coefficient: 312.8369743429351
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -345.09678425383987
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 4.356091375740053
          powers: {alpha: 1, p_hat: 2}
      - - coefficient: 6.440621733429466
          powers: {p_hat: 1}
        - coefficient: 5.678730045748379
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -44.031524151519186
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 33.82147017433446
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -9.096517724855298
          powers: {p_hat: 2}
        - coefficient: 440.1203967652459
          powers: {p_hat: 3}
        - coefficient: -1475.9344898956865
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 1633.9642363128144
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -619.0857850773099
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 25.249497046734415
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -16.636550753468928
          powers: {alpha: 2, p_hat: 2}
      - - coefficient: 198.01279654366152
          powers: {p_hat: 3}
        - coefficient: -4.412560933409574
          powers: {p_hat: 1}
        - coefficient: 7.87651356610837
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 0.9006552488753309
          powers: {p_hat: 2}
        - coefficient: -0.7600466670501592
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -3.420836910124279
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -592.0300965596873
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 546.9699901749036
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -168.41085812732706
          powers: {alpha: 3, p_hat: 3}
      - - coefficient: -1.4071293033819026
          powers: {p_hat: 1}
        - coefficient: 2.124722277170485
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -0.5542858717454472
          powers: {p_hat: 3}
        - coefficient: -0.659048489353555
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -15.851943045985967
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 0.4977488079637118
          powers: {p_hat: 2}
        - coefficient: -0.40217814103458105
          powers: {alpha: 1, p_hat: 2}
      - - coefficient: -2.802441820254323
          powers: {p_hat: 1}
        - coefficient: 218.34673183785992
          powers: {p_hat: 3}
        - coefficient: 4.034107956166167
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -1.313423570227143
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -401.2242172951716
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 222.20867729267994
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -41.065006606864884
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 12.479249806016394
          powers: {p_hat: 2}
        - coefficient: -20.842007736537628
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 10.901967180210796
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -1.6994481331206794
          powers: {alpha: 3, p_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      scale: 1.0
    - kind: blended
      name: Cl_r_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.420757784768378
          powers: {r_hat: 1}
        - coefficient: 3.8992095634419988
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 9.18264282455224
          powers: {r_hat: 1}
        - coefficient: 91.38406696455493
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 323.02333261307575
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -76.461963938605
          powers: {r_hat: 1}
        - coefficient: 522.0437351442357
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -1062.884113591336
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -7.36452534580831
          powers: {r_hat: 1}
        - coefficient: 65.93857055582293
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -59.65717276388593
          powers: {r_hat: 1}
        - coefficient: 164.6877693496818
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -55.79901447307844
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -93.77913339775516
          powers: {r_hat: 1}
        - coefficient: 157.21989886393447
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 2006.9710298237699
          powers: {r_hat: 3}
        - coefficient: -14078.120457181129
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 33006.40553452505
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -26029.232286934006
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 225.93518940530453
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -401.11788627984413
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: 51.76426773058928
          powers: {r_hat: 1}
        - coefficient: -63.9543683639362
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -72.96859433537101
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 93.31180287855852
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 5906.245167166718
          powers: {r_hat: 3}
        - coefficient: -13829.586512452734
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 8045.319566171349
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: -1612.9879750115965
          powers: {r_hat: 3}
        - coefficient: 6077.47596930726
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -7072.956336631371
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 2491.0346766822618
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -35.732509791287114
          powers: {r_hat: 1}
        - coefficient: 71.42712455967052
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -35.89892008054182
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 3847.5299919308613
          powers: {r_hat: 3}
        - coefficient: -9517.095377496453
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 7584.589075179088
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -2017.4141181778677
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 13.738500860103807
          powers: {r_hat: 1}
        - coefficient: -25.00476942492453
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 13.355826077708262
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -1.7659207624521662
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: -203.7492513565591
          powers: {r_hat: 3}
        - coefficient: -8.823424667390428
          powers: {r_hat: 1}
        - coefficient: 306.52889400729146
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 11.95688759406313
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -4.101226343531799
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -325.2749087632133
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 100.09926352704221
          powers: {alpha: 3, r_hat: 3}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      scale: 1.0
    Cm:
    - kind: blended
      name: Cm_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -9.0559729978099
          powers: {beta: 2}
        - coefficient: -24.78642779917158
          powers: {alpha: 1, beta: 2}
        - coefficient: -11.32940078319114
          powers: {}
        - coefficient: -108.41800288351264
          powers: {alpha: 1}
        - coefficient: 3.53880138769894
          powers: {beta: 4}
        - coefficient: -295.6445806671323
          powers: {alpha: 2}
      - - coefficient: 13.678395677188059
          powers: {}
        - coefficient: -42.78995379883586
          powers: {alpha: 1}
        - coefficient: -14.875059614518374
          powers: {beta: 2}
        - coefficient: 15.072265177784447
          powers: {beta: 4}
        - coefficient: 936.8355604899056
          powers: {alpha: 2}
        - coefficient: -480.6362676572268
          powers: {alpha: 1, beta: 2}
        - coefficient: 352.4694421890542
          powers: {alpha: 1, beta: 4}
        - coefficient: -1709.8474651893466
          powers: {alpha: 2, beta: 2}
        - coefficient: 1751.699937381104
          powers: {alpha: 2, beta: 4}
        - coefficient: 1735.2051642314495
          powers: {alpha: 3}
        - coefficient: -16882.487130638987
          powers: {alpha: 3, beta: 2}
        - coefficient: 12814.906103131772
          powers: {alpha: 3, beta: 4}
        - coefficient: 42.41025317549237
          powers: {beta: 6}
        - coefficient: 504.9033443200665
          powers: {alpha: 1, beta: 6}
        - coefficient: 2806.0958015408605
          powers: {alpha: 2, beta: 6}
        - coefficient: 9323.990357647168
          powers: {alpha: 3, beta: 6}
      - - coefficient: -30.689785988222482
          powers: {}
        - coefficient: -21.917857876463938
          powers: {alpha: 1}
        - coefficient: 160.09679717499546
          powers: {beta: 2}
        - coefficient: -131.1795641387207
          powers: {beta: 4}
        - coefficient: 860.3205077079314
          powers: {alpha: 2}
        - coefficient: -336.60974202754466
          powers: {beta: 6}
        - coefficient: 1534.2396104715217
          powers: {alpha: 1, beta: 6}
        - coefficient: 159.69216254764015
          powers: {alpha: 1, beta: 2}
        - coefficient: -4454.303149800385
          powers: {alpha: 2, beta: 2}
        - coefficient: -102.25846008815515
          powers: {alpha: 3}
        - coefficient: -153.64077283197923
          powers: {alpha: 1, beta: 4}
        - coefficient: 3644.431066013665
          powers: {alpha: 2, beta: 4}
        - coefficient: -2536.4060156307874
          powers: {alpha: 3, beta: 2}
        - coefficient: 4533.610557127885
          powers: {alpha: 3, beta: 4}
      - - coefficient: -34.32703943033763
          powers: {}
        - coefficient: -29.907938789202824
          powers: {alpha: 1}
        - coefficient: 194.41287037716174
          powers: {beta: 2}
        - coefficient: 219.02306065000425
          powers: {alpha: 1, beta: 2}
        - coefficient: -160.6779616535872
          powers: {beta: 4}
        - coefficient: 163.57391705274634
          powers: {alpha: 2}
        - coefficient: 575.4953057919413
          powers: {alpha: 3}
        - coefficient: -303.9099094300256
          powers: {beta: 6}
        - coefficient: 820.833911680602
          powers: {alpha: 1, beta: 6}
        - coefficient: -245.50238516863104
          powers: {alpha: 1, beta: 4}
        - coefficient: -346.8175791002994
          powers: {alpha: 2, beta: 2}
        - coefficient: -5029.356504953706
          powers: {alpha: 3, beta: 2}
        - coefficient: -509.05542600764073
          powers: {alpha: 2, beta: 4}
        - coefficient: 6562.950224425232
          powers: {alpha: 3, beta: 4}
      - - coefficient: -35.69597592188077
          powers: {}
        - coefficient: 0.32479194000474393
          powers: {alpha: 1}
        - coefficient: 158.08664687957048
          powers: {beta: 2}
        - coefficient: 153.60711271124396
          powers: {alpha: 2}
        - coefficient: 77.94824862631114
          powers: {alpha: 1, beta: 2}
        - coefficient: -68.70046810790316
          powers: {beta: 4}
        - coefficient: -201.72126136080504
          powers: {alpha: 1, beta: 4}
        - coefficient: -464.9843649373407
          powers: {alpha: 2, beta: 2}
        - coefficient: -151.34269774775976
          powers: {alpha: 2, beta: 4}
        - coefficient: -30.539660210502248
          powers: {alpha: 3}
        - coefficient: -136.8023344381341
          powers: {beta: 6}
        - coefficient: 276.4868641281325
          powers: {alpha: 1, beta: 6}
        - coefficient: -592.2412703582523
          powers: {alpha: 3, beta: 2}
        - coefficient: 1583.3300632538915
          powers: {alpha: 3, beta: 4}
      - - coefficient: -34.13818408628204
          powers: {}
        - coefficient: 32.16443187705766
          powers: {alpha: 1}
        - coefficient: 132.77023784788926
          powers: {beta: 2}
        - coefficient: 122.98821021718864
          powers: {alpha: 2}
        - coefficient: -151.48973796429536
          powers: {alpha: 3}
        - coefficient: -62.30603161054053
          powers: {beta: 4}
        - coefficient: -47.4521689800189
          powers: {beta: 6}
        - coefficient: 6.618940584578704
          powers: {alpha: 1, beta: 6}
        - coefficient: -91.43244724825804
          powers: {alpha: 1, beta: 2}
        - coefficient: -446.626693169391
          powers: {alpha: 2, beta: 2}
        - coefficient: 445.2071866057268
          powers: {alpha: 3, beta: 2}
        - coefficient: -19.206023287679585
          powers: {alpha: 1, beta: 4}
        - coefficient: 174.2230168089256
          powers: {alpha: 2, beta: 4}
        - coefficient: 251.29814417533436
          powers: {alpha: 2, beta: 6}
        - coefficient: -237.63450505708894
          powers: {alpha: 3, beta: 6}
        - coefficient: -0.7276320414827658
          powers: {beta: 5}
        - coefficient: 4.498778843383397
          powers: {alpha: 1, beta: 5}
        - coefficient: -9.044940112422518
          powers: {alpha: 2, beta: 5}
        - coefficient: 5.7928637970645
          powers: {alpha: 3, beta: 5}
      - - coefficient: 6.80395817302093
          powers: {}
        - coefficient: -5.820739054269119
          powers: {alpha: 1}
        - coefficient: 14.981704595532081
          powers: {beta: 2}
        - coefficient: -29.21477336167237
          powers: {alpha: 1, beta: 2}
        - coefficient: -17.98243003933624
          powers: {alpha: 2}
        - coefficient: -133.39773610074946
          powers: {beta: 4}
        - coefficient: 316.4666609067877
          powers: {alpha: 1, beta: 4}
        - coefficient: -188.80315328269705
          powers: {alpha: 2, beta: 4}
        - coefficient: 1.6019506813858204
          powers: {beta: 5}
        - coefficient: -3.145994045257106
          powers: {alpha: 1, beta: 5}
        - coefficient: 1.101613321880871
          powers: {alpha: 2, beta: 5}
        - coefficient: 17.267146694099672
          powers: {alpha: 3}
        - coefficient: 7.061463100978487
          powers: {alpha: 2, beta: 2}
        - coefficient: 6.712315742856189
          powers: {alpha: 3, beta: 2}
        - coefficient: 4.086294367765348
          powers: {beta: 3}
        - coefficient: -17.080553599694607
          powers: {alpha: 1, beta: 3}
        - coefficient: 22.997404125744627
          powers: {alpha: 2, beta: 3}
        - coefficient: -9.839200681923597
          powers: {alpha: 3, beta: 3}
      - - coefficient: -6.622179858191258
          powers: {}
        - coefficient: 12.640187734978628
          powers: {alpha: 1}
        - coefficient: -1.672200681732007
          powers: {beta: 1}
        - coefficient: 3.680265297115835
          powers: {alpha: 1, beta: 1}
        - coefficient: -2.019359808207335
          powers: {alpha: 2, beta: 1}
        - coefficient: -7.011667093621979
          powers: {alpha: 2}
        - coefficient: -18.98908295918525
          powers: {beta: 2}
        - coefficient: -0.17111109322376344
          powers: {beta: 5}
        - coefficient: 84.60489377086937
          powers: {alpha: 1, beta: 2}
        - coefficient: -113.8039720069666
          powers: {alpha: 2, beta: 2}
        - coefficient: 48.18310557689293
          powers: {alpha: 3, beta: 2}
        - coefficient: 31.463620996740207
          powers: {beta: 4}
        - coefficient: -88.24780874187776
          powers: {alpha: 1, beta: 4}
        - coefficient: 78.70591080697412
          powers: {alpha: 2, beta: 4}
        - coefficient: -21.36996255481875
          powers: {alpha: 3, beta: 4}
      - - coefficient: 1.0390300533607213
          powers: {}
        - coefficient: 2.094067524622862
          powers: {alpha: 1}
        - coefficient: -0.1827574329868848
          powers: {beta: 4}
        - coefficient: 0.21745478335819168
          powers: {alpha: 1, beta: 4}
        - coefficient: -21.185860270539393
          powers: {beta: 2}
        - coefficient: 31.274230744784166
          powers: {alpha: 1, beta: 2}
        - coefficient: -11.695359576953123
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.009341462469303872
          powers: {beta: 5}
        - coefficient: 1.38593336877022
          powers: {alpha: 2, beta: 4}
        - coefficient: -18.025038876366207
          powers: {beta: 3}
        - coefficient: 47.502436584247405
          powers: {alpha: 1, beta: 3}
        - coefficient: -41.94495958921316
          powers: {alpha: 2, beta: 3}
        - coefficient: 12.375679408292324
          powers: {alpha: 3, beta: 3}
        - coefficient: 3.739193046341159
          powers: {beta: 1}
        - coefficient: -6.905350257914885
          powers: {alpha: 2}
        - coefficient: 3.0185487138440483
          powers: {alpha: 3}
        - coefficient: -6.0341111717263445
          powers: {alpha: 1, beta: 1}
        - coefficient: 2.3986742517230373
          powers: {alpha: 2, beta: 1}
      - - coefficient: 25.22415156580623
          powers: {}
        - coefficient: 2.5549203044214805
          powers: {beta: 4}
        - coefficient: -59.47591269248833
          powers: {alpha: 1}
        - coefficient: 0.7004626755012638
          powers: {alpha: 1, beta: 4}
        - coefficient: -69.2940957576942
          powers: {beta: 2}
        - coefficient: 156.32077847404096
          powers: {alpha: 1, beta: 2}
        - coefficient: 11.421699006773014
          powers: {beta: 1}
        - coefficient: -21.629979902989625
          powers: {alpha: 1, beta: 1}
        - coefficient: -120.86337777628611
          powers: {alpha: 2, beta: 2}
        - coefficient: 13.140964789050336
          powers: {alpha: 2, beta: 1}
        - coefficient: -2.527377276157132
          powers: {alpha: 3, beta: 1}
        - coefficient: -0.672890471618447
          powers: {alpha: 2, beta: 4}
        - coefficient: 45.0260993592924
          powers: {alpha: 2}
        - coefficient: -11.51254865085603
          powers: {alpha: 3}
        - coefficient: 31.918483192034206
          powers: {alpha: 3, beta: 2}
        - coefficient: -6.296104133852702
          powers: {beta: 3}
        - coefficient: 6.419933617417924
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.05353883658254342
          powers: {alpha: 2, beta: 3}
        - coefficient: -1.0260465805178114
          powers: {alpha: 3, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: Cm_elevator-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 1.9777184850194758
          powers: {elevator: 1}
        - coefficient: 0.5344797494298504
          powers: {beta: 4, elevator: 1}
        - coefficient: -7.901254851705194
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -338.4275018443603
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -15.192012288210826
          powers: {beta: 2, elevator: 1}
        - coefficient: 17.38025019944608
          powers: {alpha: 1, elevator: 1}
        - coefficient: 5.4046114298397425
          powers: {beta: 5, elevator: 1}
        - coefficient: 94.31262884332207
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -10.440892117667833
          powers: {beta: 3, elevator: 1}
        - coefficient: -96.36859335654606
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.5608142778783364
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.016234576576036747
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 14.820845270847189
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -143.98612399644418
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -271.71442098627364
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 4.404909799177165
          powers: {elevator: 1}
        - coefficient: -0.22379256554141533
          powers: {beta: 1, elevator: 1}
        - coefficient: 99.17248922038958
          powers: {alpha: 1, elevator: 1}
        - coefficient: 20.46569135705675
          powers: {beta: 2, elevator: 1}
        - coefficient: -21.596712583661308
          powers: {beta: 5, elevator: 1}
        - coefficient: -11.969874899342406
          powers: {beta: 4, elevator: 1}
        - coefficient: 14.228883805639683
          powers: {beta: 3, elevator: 1}
        - coefficient: -148.06042131679783
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 446.46197129275697
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -255.49553157996652
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 215.8121244276655
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -61.48479699672479
          powers: {elevator: 1}
        - coefficient: 446.05476788267646
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1085.1611431728945
          powers: {alpha: 2, elevator: 1}
        - coefficient: 44.01041248640603
          powers: {beta: 5, elevator: 1}
        - coefficient: -690.8829331717337
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -16.04082351732577
          powers: {beta: 4, elevator: 1}
        - coefficient: -485.84043240657365
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -30.557314945204112
          powers: {beta: 2, elevator: 1}
        - coefficient: 607.8638772293378
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 2589.5723403741304
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -5362.2093187725
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 14.467993972503903
          powers: {elevator: 1}
        - coefficient: 343.019641020652
          powers: {beta: 2, elevator: 1}
        - coefficient: -155.28881812811102
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 118.0675286918109
          powers: {beta: 4, elevator: 1}
        - coefficient: -210.29458174607868
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 628.2696296922551
          powers: {beta: 5, elevator: 1}
        - coefficient: -3053.8052941703154
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -1867.000494357554
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -1397.8269757088767
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -4353.6373439151575
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 12227.395524660553
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.07108649986847801
          powers: {beta: 3, elevator: 1}
        - coefficient: 4232.47649328414
          powers: {alpha: 2, beta: 5, elevator: 1}
      - - coefficient: -45.46354158028735
          powers: {elevator: 1}
        - coefficient: 144.26171191840373
          powers: {alpha: 1, elevator: 1}
        - coefficient: -91.76400795427753
          powers: {alpha: 2, elevator: 1}
        - coefficient: 76.85717312848213
          powers: {beta: 4, elevator: 1}
        - coefficient: -724.9015722484355
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -54.88573258283572
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2508.103145805132
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.09518987979428055
          powers: {beta: 3, elevator: 1}
        - coefficient: 333.0971337472084
          powers: {beta: 2, elevator: 1}
        - coefficient: -84.54938796416596
          powers: {beta: 5, elevator: 1}
        - coefficient: 142.54241354342022
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -100.22702454188367
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2230.883765780857
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2392.591820664667
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -65.4076739879642
          powers: {elevator: 1}
        - coefficient: 159.7510669723791
          powers: {beta: 2, elevator: 1}
        - coefficient: 198.2006092889887
          powers: {alpha: 1, elevator: 1}
        - coefficient: -215.04268084991594
          powers: {beta: 4, elevator: 1}
        - coefficient: -417.60420237845346
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -5.113278413551085
          powers: {beta: 5, elevator: 1}
        - coefficient: 5.575990304632967
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -154.22368032759422
          powers: {alpha: 2, elevator: 1}
        - coefficient: 266.17338446850744
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 320.6149522479117
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 0.8310973151766621
          powers: {elevator: 1}
        - coefficient: 27.218854060497804
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.8482979438335352
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.8723137066024966
          powers: {beta: 5, elevator: 1}
        - coefficient: -86.94295519032461
          powers: {beta: 4, elevator: 1}
        - coefficient: 15.512034975435547
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 105.92157862047907
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2.7109200152455055
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -117.28284804999873
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 74.82799289500116
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 0.11945906497548987
          powers: {elevator: 1}
        - coefficient: -2.3940077098700527
          powers: {beta: 5, elevator: 1}
        - coefficient: -96.5928780222973
          powers: {beta: 2, elevator: 1}
        - coefficient: 216.1215553738988
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -30.170684476821677
          powers: {beta: 4, elevator: 1}
        - coefficient: 31.595186898033585
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -120.3355557264862
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 8.397127120110222
          powers: {alpha: 1, elevator: 1}
        - coefficient: -22.537186691576093
          powers: {alpha: 2, elevator: 1}
        - coefficient: 13.372665285036891
          powers: {alpha: 3, elevator: 1}
        - coefficient: 2.3178337488667546
          powers: {beta: 3, elevator: 1}
        - coefficient: -2.0297558199892873
          powers: {alpha: 1, beta: 3, elevator: 1}
      - - coefficient: -43.0888039945284
          powers: {elevator: 1}
        - coefficient: -0.44184628627190126
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.6931630599443388
          powers: {beta: 5, elevator: 1}
        - coefficient: -398.9450470627511
          powers: {beta: 4, elevator: 1}
        - coefficient: 841.2461168241625
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -575.4900616928795
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 128.37966830573498
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 85.23190824022308
          powers: {alpha: 1, elevator: 1}
        - coefficient: -53.5619471924222
          powers: {alpha: 2, elevator: 1}
        - coefficient: 9.957853275239149
          powers: {alpha: 3, elevator: 1}
        - coefficient: 304.0901404430452
          powers: {beta: 2, elevator: 1}
        - coefficient: -574.4113087992848
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 325.39704283083137
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -48.94748484666223
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -69.06056072142682
          powers: {elevator: 1}
        - coefficient: 430.8068558582734
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.7754354493817349
          powers: {beta: 3, elevator: 1}
        - coefficient: -586.2026464452047
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 173.53128827952705
          powers: {alpha: 1, elevator: 1}
        - coefficient: -144.40899867285054
          powers: {alpha: 2, elevator: 1}
        - coefficient: 39.46052371236635
          powers: {alpha: 3, elevator: 1}
        - coefficient: -185.01902555541216
          powers: {beta: 2, elevator: 1}
        - coefficient: 284.5738379652274
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -109.36117045407012
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -87.97745063939136
          powers: {beta: 4, elevator: 1}
        - coefficient: 66.30259644021832
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 184.83429568077963
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 9.77618872348202
          powers: {alpha: 3, beta: 6, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: blended
      name: Cm_elevator-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -2.922170286220589
          powers: {elevator: 1}
        - coefficient: 1.031182262339779
          powers: {beta: 1, elevator: 1}
        - coefficient: 9.458049004007684
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 93.00851544696751
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 467.17292698954043
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -18.100830481107195
          powers: {alpha: 1, elevator: 1}
        - coefficient: -95.41962798386596
          powers: {beta: 2, elevator: 1}
        - coefficient: -11.417728715275203
          powers: {beta: 5, elevator: 1}
        - coefficient: -159.65794620627562
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 120.2693853540544
          powers: {beta: 4, elevator: 1}
        - coefficient: -412.8674626768465
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 5.817436710525003
          powers: {beta: 3, elevator: 1}
        - coefficient: 85.70941707524739
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 498.68667695180477
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -17.211105479902532
          powers: {elevator: 1}
        - coefficient: -54.182244979524754
          powers: {beta: 4, elevator: 1}
        - coefficient: 1939.9653494736478
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -8293.953374592928
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 60348.889552229564
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -194.19133809474093
          powers: {alpha: 1, elevator: 1}
        - coefficient: 120.31970426443814
          powers: {beta: 2, elevator: 1}
        - coefficient: 32.55276124577516
          powers: {beta: 5, elevator: 1}
        - coefficient: -441.5100969512383
          powers: {alpha: 2, elevator: 1}
        - coefficient: -20.537778831095697
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.03436749235534363
          powers: {beta: 1, elevator: 1}
        - coefficient: -780.1919595847935
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 10975.082341037925
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -38053.30600991912
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 149.7960113713083
          powers: {elevator: 1}
        - coefficient: -0.9368817216310161
          powers: {beta: 6, elevator: 1}
        - coefficient: -1079.792711238974
          powers: {alpha: 1, elevator: 1}
        - coefficient: -83.34912142350552
          powers: {beta: 5, elevator: 1}
        - coefficient: 64.83285017569288
          powers: {beta: 3, elevator: 1}
        - coefficient: -419.61622479670535
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 379.8577014174065
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 1171.515342839247
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 547.1240917974301
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -356.4352512208964
          powers: {beta: 2, elevator: 1}
        - coefficient: 2643.7091867434956
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 2633.78257460161
          powers: {alpha: 2, elevator: 1}
        - coefficient: -242.51452569690463
          powers: {beta: 4, elevator: 1}
        - coefficient: 508.62652502078595
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 3.28509513804875
          powers: {elevator: 1}
        - coefficient: -115.74142584610145
          powers: {beta: 4, elevator: 1}
        - coefficient: 191.47804773860207
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2631.8711767092173
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -332.6878055364213
          powers: {alpha: 1, elevator: 1}
        - coefficient: 799.2584579223926
          powers: {alpha: 2, elevator: 1}
        - coefficient: -106.48352137211582
          powers: {beta: 5, elevator: 1}
        - coefficient: 227.8343512912012
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -672.5246319755385
          powers: {beta: 2, elevator: 1}
        - coefficient: 619.3630906723005
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 6879.382828793399
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -8689.127321498961
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -9213.626829804858
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 21.598934393459785
          powers: {elevator: 1}
        - coefficient: -180.79368612534657
          powers: {alpha: 1, elevator: 1}
        - coefficient: -729.2064774974875
          powers: {beta: 2, elevator: 1}
        - coefficient: 727.5888778953068
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 5611.665924286801
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 265.18550555479936
          powers: {alpha: 2, elevator: 1}
        - coefficient: 331.23335479097165
          powers: {beta: 4, elevator: 1}
        - coefficient: 372.26888325503467
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -8851.780005932305
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -11.611430123258453
          powers: {beta: 3, elevator: 1}
        - coefficient: 22.87551915015279
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -4450.481584215805
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 5401.6403854587725
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -6.958644573933707
          powers: {elevator: 1}
        - coefficient: 3.9463519963416616
          powers: {alpha: 1, elevator: 1}
        - coefficient: -257.4491943905845
          powers: {beta: 2, elevator: 1}
        - coefficient: -69.61068778287826
          powers: {beta: 4, elevator: 1}
        - coefficient: 1188.808996626313
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 106.26849473191601
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 9.039501852271213
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.1709104942953714
          powers: {beta: 5, elevator: 1}
        - coefficient: -1247.248145483129
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 5.420317247881152
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -1.0628504910750751
          powers: {elevator: 1}
        - coefficient: -8.296304192821669
          powers: {alpha: 1, elevator: 1}
        - coefficient: 417.08892956907323
          powers: {beta: 2, elevator: 1}
        - coefficient: 9.16570336532734
          powers: {beta: 4, elevator: 1}
        - coefficient: 26.508712435254925
          powers: {alpha: 2, elevator: 1}
        - coefficient: -17.554969929863663
          powers: {alpha: 3, elevator: 1}
        - coefficient: 2.682046198346479
          powers: {beta: 5, elevator: 1}
        - coefficient: -1041.7393886842483
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 647.5668330945309
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 12.986739519095728
          powers: {beta: 6, elevator: 1}
        - coefficient: -17.611547414197066
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -2.0891584026548613
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -10.739657434919538
          powers: {elevator: 1}
        - coefficient: -23.342883853014076
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.9458028057341625
          powers: {beta: 5, elevator: 1}
        - coefficient: 4.30525415883512
          powers: {beta: 4, elevator: 1}
        - coefficient: 20.20577845733222
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.3795334985670404
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 43.399361571568456
          powers: {alpha: 1, elevator: 1}
        - coefficient: -49.78153887305238
          powers: {alpha: 2, elevator: 1}
        - coefficient: 17.557550990982396
          powers: {alpha: 3, elevator: 1}
        - coefficient: -521.5404371893858
          powers: {beta: 6, elevator: 1}
        - coefficient: 1398.46170125944
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1197.740913244089
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 320.90675655017066
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: 77.11142872798229
          powers: {elevator: 1}
        - coefficient: -188.79642923496473
          powers: {alpha: 1, elevator: 1}
        - coefficient: 154.96483998504036
          powers: {alpha: 2, elevator: 1}
        - coefficient: -42.36834691089177
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1011.2068140203645
          powers: {beta: 4, elevator: 1}
        - coefficient: -2412.9597442916647
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1934.1250807607967
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -492.9725787297654
          powers: {beta: 2, elevator: 1}
        - coefficient: 1143.962447907006
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -889.8216354029349
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 231.7825431163627
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -521.4338055194602
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 1.8420036666180706
          powers: {beta: 5, elevator: 1}
      - - coefficient: -58.57093272489373
          powers: {elevator: 1}
        - coefficient: 93.1424443205491
          powers: {alpha: 1, elevator: 1}
        - coefficient: -36.772287117108405
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1431.4631023619777
          powers: {beta: 4, elevator: 1}
        - coefficient: 2758.962314707021
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.4244988247425359
          powers: {beta: 5, elevator: 1}
        - coefficient: -1672.8852679351742
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 306.1395869352919
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 904.09677069203
          powers: {beta: 2, elevator: 1}
        - coefficient: -1747.09699963928
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1066.970275131476
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -198.69317723060186
          powers: {alpha: 3, beta: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: blended
      name: Cm_elevator-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -23.957535990308713
          powers: {elevator: 1}
        - coefficient: -1.637267773620723
          powers: {beta: 5, elevator: 1}
        - coefficient: -341.4946833441783
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2073.014278579114
          powers: {alpha: 2, elevator: 1}
        - coefficient: -5219.815511593427
          powers: {alpha: 3, elevator: 1}
        - coefficient: 44.88677120927777
          powers: {beta: 2, elevator: 1}
        - coefficient: -31.57455103872533
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -21.435396701499965
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 191.38455724331692
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -39.665253754635145
          powers: {beta: 4, elevator: 1}
        - coefficient: -146.11374637614833
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 15.886996719908934
          powers: {elevator: 1}
        - coefficient: -161.33421179799456
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.723010453644094
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.5583117122865688
          powers: {beta: 6, elevator: 1}
        - coefficient: -84.10393247661587
          powers: {beta: 2, elevator: 1}
        - coefficient: -137.41308305991765
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -8018.828292911173
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -81.73081909779627
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 36.60439050194867
          powers: {beta: 4, elevator: 1}
        - coefficient: -284.55220417167027
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 4427.382617803081
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -286.4430332704941
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 23.479348622312884
          powers: {elevator: 1}
        - coefficient: -27.830949111371794
          powers: {alpha: 1, elevator: 1}
        - coefficient: 428.10594602576833
          powers: {beta: 2, elevator: 1}
        - coefficient: -578.5972411854046
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 20.321916033568087
          powers: {beta: 5, elevator: 1}
        - coefficient: -92.05857181593706
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.33077409030854044
          powers: {beta: 1, elevator: 1}
        - coefficient: -614.7231963144823
          powers: {alpha: 2, elevator: 1}
        - coefficient: 431.59082618085904
          powers: {alpha: 3, elevator: 1}
        - coefficient: -5609.491895048973
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -105.519135190473
          powers: {beta: 4, elevator: 1}
        - coefficient: 31531.170600715268
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 26.657559781771894
          powers: {elevator: 1}
        - coefficient: 49.08842835235939
          powers: {alpha: 1, elevator: 1}
        - coefficient: -334.32624066948273
          powers: {alpha: 2, elevator: 1}
        - coefficient: -565.1028676624228
          powers: {beta: 2, elevator: 1}
        - coefficient: 254.68402476075894
          powers: {beta: 4, elevator: 1}
        - coefficient: -965.6085985090818
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 5.838181170958514
          powers: {beta: 1, elevator: 1}
        - coefficient: -31.357924331988198
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 2.7420445003006306
          powers: {beta: 5, elevator: 1}
        - coefficient: 42.92935139833911
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 993.8166040517334
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 1.1336802927617924
          powers: {elevator: 1}
        - coefficient: 312.4887870095309
          powers: {beta: 2, elevator: 1}
        - coefficient: 48.27124880386003
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1351.6731258467535
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1493.9395792424627
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.9609020159008707
          powers: {beta: 3, elevator: 1}
        - coefficient: 896.9698507175398
          powers: {beta: 4, elevator: 1}
        - coefficient: -6.460607171602166
          powers: {alpha: 2, elevator: 1}
        - coefficient: -233.50122719813876
          powers: {alpha: 3, elevator: 1}
        - coefficient: -3483.4484885775173
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 3621.067206147557
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: 39.87580696796778
          powers: {elevator: 1}
        - coefficient: -36.63367302649991
          powers: {beta: 2, elevator: 1}
        - coefficient: -52.78222357552571
          powers: {alpha: 1, elevator: 1}
        - coefficient: 60.334360405695136
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -108.42866558317381
          powers: {beta: 4, elevator: 1}
        - coefficient: 157.70691418970625
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.18919954043795667
          powers: {beta: 3, elevator: 1}
        - coefficient: -81.44597761181141
          powers: {alpha: 2, elevator: 1}
        - coefficient: 108.22004707593767
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 3.4368639074778797
          powers: {elevator: 1}
        - coefficient: -17.629282336460825
          powers: {beta: 2, elevator: 1}
        - coefficient: 21.417319791148696
          powers: {beta: 4, elevator: 1}
        - coefficient: 30.569300129849886
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 13.484847507044911
          powers: {alpha: 1, elevator: 1}
        - coefficient: -56.80282193232107
          powers: {alpha: 2, elevator: 1}
        - coefficient: 42.167453557434996
          powers: {alpha: 3, elevator: 1}
        - coefficient: -361.78809143789306
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 829.3112062862828
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -533.2178111359501
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.1800534619285517
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.25418507907913745
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.08440237797075886
          powers: {beta: 3, elevator: 1}
      - - coefficient: -6.825100652932087
          powers: {elevator: 1}
        - coefficient: -158.39921325710625
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.820297104462793
          powers: {alpha: 1, elevator: 1}
        - coefficient: 26.10896829529951
          powers: {alpha: 2, elevator: 1}
        - coefficient: 359.7963983584524
          powers: {beta: 4, elevator: 1}
        - coefficient: 349.25544869818276
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -190.46615556138704
          powers: {beta: 6, elevator: 1}
        - coefficient: 676.1572297591697
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -783.4342419062486
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 297.9068194957604
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -186.52332629468216
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -759.7378912750655
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 396.56171400626994
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -15.102822824655219
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -26.13369402712921
          powers: {elevator: 1}
        - coefficient: 79.50229396257905
          powers: {alpha: 1, elevator: 1}
        - coefficient: -81.30059206361199
          powers: {alpha: 2, elevator: 1}
        - coefficient: 350.1103650362374
          powers: {beta: 2, elevator: 1}
        - coefficient: -671.3170965500673
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 27.618809755396747
          powers: {alpha: 3, elevator: 1}
        - coefficient: -470.8640885416703
          powers: {beta: 4, elevator: 1}
        - coefficient: 746.0335116441361
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 400.6591155944331
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -69.94668451945088
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -273.538919448013
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -16.533039060512596
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 13.445538962884484
          powers: {elevator: 1}
        - coefficient: -30.920168241085893
          powers: {alpha: 1, elevator: 1}
        - coefficient: 16.090867461235757
          powers: {alpha: 2, elevator: 1}
        - coefficient: 840.4465425990704
          powers: {beta: 4, elevator: 1}
        - coefficient: -1240.1116165288279
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -105.62819501698719
          powers: {beta: 2, elevator: 1}
        - coefficient: -48.385320783092205
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 254.29451059838505
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -119.0106918738551
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 458.81837256981106
          powers: {alpha: 2, beta: 4, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: Cm_elevator+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -348.3987479212038
          powers: {beta: 4, elevator: 1}
        - coefficient: -5019.740017665299
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -29904.322892366814
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -73905.8880848679
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -2.861717728044949
          powers: {beta: 5, elevator: 1}
        - coefficient: 154.21576353305417
          powers: {beta: 2, elevator: 1}
        - coefficient: 2191.7835830614067
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 12833.455634647198
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 30826.613474769056
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -1.0953790178953733
          powers: {beta: 1, elevator: 1}
        - coefficient: -8.719249665781232
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.0408490981468698
          powers: {elevator: 1}
      - - coefficient: 0.9382970502310717
          powers: {beta: 1, elevator: 1}
        - coefficient: -11.207598441802087
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.002960837113119156
          powers: {beta: 3, elevator: 1}
        - coefficient: -2.1701558163544785
          powers: {elevator: 1}
        - coefficient: -126.135146661389
          powers: {beta: 2, elevator: 1}
        - coefficient: 872.7420636708347
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 288.31183673118704
          powers: {beta: 4, elevator: 1}
        - coefficient: -1958.697091829141
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -7.652577957802038
          powers: {beta: 5, elevator: 1}
        - coefficient: -113.61297404665638
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 6.884584641330144
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -46.17658264081458
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 68.7253338044767
          powers: {beta: 6, elevator: 1}
        - coefficient: 535.3251060163193
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 1476.7528596723673
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: -566.9259188207735
          powers: {beta: 6, elevator: 1}
        - coefficient: 4741.095442802606
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 14.967238131187486
          powers: {elevator: 1}
        - coefficient: 50.36718474797357
          powers: {beta: 5, elevator: 1}
        - coefficient: -244.5180963540882
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -40.33044816129771
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.2118781559868631
          powers: {beta: 1, elevator: 1}
        - coefficient: 84.27194763463048
          powers: {beta: 4, elevator: 1}
        - coefficient: -15229.432686467853
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 18935.45910176581
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -283.9004960408432
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1253.5926243963563
          powers: {alpha: 2, elevator: 1}
        - coefficient: -5224.755327166549
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 45.383289431959376
          powers: {beta: 2, elevator: 1}
        - coefficient: 30.725724067580202
          powers: {beta: 4, elevator: 1}
        - coefficient: -868.1925249232938
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2704.5113391458785
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -101.79187134544667
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -17.67308299498524
          powers: {beta: 3, elevator: 1}
        - coefficient: 172.94844174497462
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 57.35580669310126
          powers: {elevator: 1}
        - coefficient: 16.381782761529212
          powers: {beta: 5, elevator: 1}
        - coefficient: -531.248713025459
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 195.72861673338443
          powers: {alpha: 1, elevator: 1}
        - coefficient: -922.1763085823748
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 38.21233199129215
          powers: {elevator: 1}
        - coefficient: -94.5831925080537
          powers: {beta: 6, elevator: 1}
        - coefficient: 75.14558095656419
          powers: {alpha: 1, elevator: 1}
        - coefficient: -335.5357715917612
          powers: {alpha: 2, elevator: 1}
        - coefficient: 132.18684010815258
          powers: {beta: 3, elevator: 1}
        - coefficient: -15.219137910695178
          powers: {beta: 5, elevator: 1}
        - coefficient: 27.684732361143485
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 243.40014191235275
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 17.24168926042983
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -439.62717387303394
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 380.8566112766249
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -26.451719419153786
          powers: {beta: 2, elevator: 1}
        - coefficient: 67.64901671577218
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -220.19095059604314
          powers: {beta: 4, elevator: 1}
        - coefficient: 391.5464329594795
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 95.02680008352802
          powers: {elevator: 1}
        - coefficient: -121.60624184664027
          powers: {alpha: 1, elevator: 1}
        - coefficient: -273.8999080533103
          powers: {alpha: 2, elevator: 1}
        - coefficient: -16.61364794489734
          powers: {beta: 2, elevator: 1}
        - coefficient: 30.937542514072646
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.407567252006024
          powers: {beta: 5, elevator: 1}
        - coefficient: -5.06095518287216
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -23.790637290755132
          powers: {beta: 4, elevator: 1}
        - coefficient: 21.981716868483428
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 384.18803489413756
          powers: {alpha: 3, elevator: 1}
        - coefficient: -433.98311463928496
          powers: {beta: 6, elevator: 1}
        - coefficient: 1502.8998373720524
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1651.3822074919665
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 556.4853723875497
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -30.464145594977367
          powers: {elevator: 1}
        - coefficient: 44.60004279953931
          powers: {alpha: 1, elevator: 1}
        - coefficient: 20.68194817888806
          powers: {alpha: 2, elevator: 1}
        - coefficient: -38.555011627349145
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.7099932709920287
          powers: {beta: 5, elevator: 1}
        - coefficient: -30.45049097317293
          powers: {beta: 2, elevator: 1}
        - coefficient: -6.169140490237083
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 91.02564135144887
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -5.591472086021806
          powers: {beta: 4, elevator: 1}
        - coefficient: -81.34150451021706
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 25.115463711947623
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 6.980992554108338
          powers: {elevator: 1}
        - coefficient: 1.2903207761273259
          powers: {beta: 5, elevator: 1}
        - coefficient: -17.91857082804123
          powers: {alpha: 1, elevator: 1}
        - coefficient: 11.618392615803474
          powers: {alpha: 2, elevator: 1}
        - coefficient: -53.4783680225242
          powers: {beta: 6, elevator: 1}
        - coefficient: 117.0860800457797
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -2.845772051510666
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -62.90057358934114
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -1.0991206786589138
          powers: {alpha: 3, elevator: 1}
        - coefficient: -6.6634155548956375
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.1241134428576514
          powers: {beta: 2, elevator: 1}
      - - coefficient: -301.962501390126
          powers: {beta: 2, elevator: 1}
        - coefficient: 539.7194074767085
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 11.87278697689167
          powers: {elevator: 1}
        - coefficient: -36.016941007003275
          powers: {alpha: 1, elevator: 1}
        - coefficient: 33.01140805398957
          powers: {alpha: 2, elevator: 1}
        - coefficient: -9.575637630572475
          powers: {alpha: 3, elevator: 1}
        - coefficient: 528.358623751618
          powers: {beta: 4, elevator: 1}
        - coefficient: -936.4335486361363
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -1.540089858837707
          powers: {beta: 5, elevator: 1}
        - coefficient: -237.18922594220456
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 406.7203070771714
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: 85.62638146244812
          powers: {beta: 2, elevator: 1}
        - coefficient: -66.24815303970493
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -16.627849849207767
          powers: {elevator: 1}
        - coefficient: 23.598010380218057
          powers: {alpha: 1, elevator: 1}
        - coefficient: -8.369452613801469
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1934.5497629168094
          powers: {beta: 6, elevator: 1}
        - coefficient: -4246.907817624378
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 3107.26178258802
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -1.4613132323731213
          powers: {beta: 5, elevator: 1}
        - coefficient: -1541.7467905482695
          powers: {beta: 4, elevator: 1}
        - coefficient: 3272.6925572650407
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2378.9987892796216
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 593.4508352816797
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -757.823982349652
          powers: {alpha: 3, beta: 6, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: Cm_elevator+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -22.326253004477966
          powers: {elevator: 1}
        - coefficient: -35.14260759856278
          powers: {beta: 2, elevator: 1}
        - coefficient: -30.749778238087536
          powers: {alpha: 1, elevator: 1}
        - coefficient: 860.5287099372829
          powers: {alpha: 2, elevator: 1}
        - coefficient: 3579.272294867744
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.4759514111086427
          powers: {beta: 5, elevator: 1}
        - coefficient: 12.618916046210915
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 119.28890984102307
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -1.1416747355174088
          powers: {beta: 6, elevator: 1}
        - coefficient: -31.07101122758366
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -6.20421357654656
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -391.31442693902386
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1339.5120564976337
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 20.961092867791397
          powers: {elevator: 1}
        - coefficient: 31.419991600823277
          powers: {beta: 2, elevator: 1}
        - coefficient: -248.4052010403579
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.10715927784731959
          powers: {beta: 3, elevator: 1}
        - coefficient: 1.7762735609949123
          powers: {beta: 4, elevator: 1}
        - coefficient: -80.42830238693767
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -352.7424723453643
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 5.515335995176569
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -27.397547994471516
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 2811.033313815929
          powers: {alpha: 2, elevator: 1}
        - coefficient: -6982.049733806019
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -46.15819954248201
          powers: {elevator: 1}
        - coefficient: -0.9828301830787646
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.11045273112600114
          powers: {beta: 1, elevator: 1}
        - coefficient: 2.0543498607894417
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.6025088131791032
          powers: {beta: 5, elevator: 1}
        - coefficient: -16.433323819514392
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 799.3580305134803
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 84.38424051129529
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1445.6072106921958
          powers: {alpha: 2, elevator: 1}
        - coefficient: -4469.54309279723
          powers: {alpha: 3, elevator: 1}
        - coefficient: -6352.970784200602
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 18620.845301216457
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -32.26245148441881
          powers: {elevator: 1}
        - coefficient: 18.06379918206568
          powers: {beta: 2, elevator: 1}
        - coefficient: 44.799816551559935
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.5214509082275494
          powers: {beta: 4, elevator: 1}
        - coefficient: 572.5404450748705
          powers: {alpha: 2, elevator: 1}
        - coefficient: -738.1814003665978
          powers: {alpha: 3, elevator: 1}
        - coefficient: 53.592982787166214
          powers: {beta: 6, elevator: 1}
        - coefficient: -579.2941482668067
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 2006.8844324927902
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -2222.9105719019603
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -606.0367077929128
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 835.5080144489625
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 6.661869989146022
          powers: {beta: 3, elevator: 1}
        - coefficient: -51.08827350385971
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 95.72683298439323
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 3.577484309706173
          powers: {beta: 5, elevator: 1}
      - - coefficient: -63.06662827280059
          powers: {elevator: 1}
        - coefficient: 129.06325464809487
          powers: {beta: 2, elevator: 1}
        - coefficient: 60.54562697625801
          powers: {alpha: 1, elevator: 1}
        - coefficient: -287.8260542864552
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -15.940654499340337
          powers: {beta: 4, elevator: 1}
        - coefficient: 39.954358781892026
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -18.330064412508627
          powers: {beta: 5, elevator: 1}
        - coefficient: 42.525901561970265
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 330.4801111915562
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.9051889569201009
          powers: {beta: 3, elevator: 1}
        - coefficient: -393.32081129825355
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -45.06106391600113
          powers: {elevator: 1}
        - coefficient: 178.6588783511521
          powers: {beta: 2, elevator: 1}
        - coefficient: 84.68796097911198
          powers: {alpha: 1, elevator: 1}
        - coefficient: -542.1513286990372
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 483.3715998816034
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -96.24507240279782
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -8.487051735722162
          powers: {beta: 5, elevator: 1}
        - coefficient: 14.027974354559415
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.37899792331693694
          powers: {beta: 4, elevator: 1}
        - coefficient: 61.88031214112041
          powers: {alpha: 2, elevator: 1}
        - coefficient: -142.95256648419044
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 33.96569627537795
          powers: {elevator: 1}
        - coefficient: 7.707189113283884
          powers: {beta: 4, elevator: 1}
        - coefficient: -85.06942519710151
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.18998239372590284
          powers: {beta: 5, elevator: 1}
        - coefficient: -8.918451155925293
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 53.493705279306724
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.4451835609631138
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -18.75911679934913
          powers: {elevator: 1}
        - coefficient: 18.866527423401035
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.3985943306206345
          powers: {beta: 5, elevator: 1}
        - coefficient: 37.52333575226153
          powers: {alpha: 1, elevator: 1}
        - coefficient: -19.19183457057504
          powers: {alpha: 2, elevator: 1}
        - coefficient: -41.60481182971285
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 23.517531250552
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 15.515770430988141
          powers: {beta: 6, elevator: 1}
        - coefficient: -16.352100039361883
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -18.16448872441909
          powers: {elevator: 1}
        - coefficient: 60.292027497196216
          powers: {alpha: 1, elevator: 1}
        - coefficient: -62.53270722031304
          powers: {alpha: 2, elevator: 1}
        - coefficient: 20.547930049119486
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.574314720163564
          powers: {beta: 5, elevator: 1}
        - coefficient: 85.45859378970984
          powers: {beta: 2, elevator: 1}
        - coefficient: -71.92893464741479
          powers: {beta: 4, elevator: 1}
        - coefficient: 151.7292396487607
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -77.14738725797484
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -242.12350481916664
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 211.60330601891928
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -56.97207803218715
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 0.4436584176369799
          powers: {elevator: 1}
        - coefficient: 5.292975024373297
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.7840369413649656
          powers: {beta: 3, elevator: 1}
        - coefficient: -143.36652438569996
          powers: {beta: 2, elevator: 1}
        - coefficient: 20.505045080597757
          powers: {beta: 4, elevator: 1}
        - coefficient: -11.382072779769857
          powers: {alpha: 2, elevator: 1}
        - coefficient: 5.2327787091650775
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.0032453596713034904
          powers: {beta: 1, elevator: 1}
        - coefficient: 268.9541557654641
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -162.6835036042108
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 31.801569116343792
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -16.30071739508574
          powers: {alpha: 1, beta: 4, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: Cm_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -17.10469507229378
          powers: {beta: 1, aileron: 1}
        - coefficient: 31.253439082318724
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -14.659899850874389
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 53.472764615901234
          powers: {beta: 3, aileron: 1}
        - coefficient: -90.74148107388706
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 39.488542538403166
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -158.51346628302207
          powers: {beta: 5, aileron: 1}
        - coefficient: 137.25093112022455
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -20.58715710197076
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -3.033520210439787
          powers: {beta: 1, aileron: 1}
        - coefficient: 78.37032683085174
          powers: {beta: 3, aileron: 1}
        - coefficient: -49.94647298167094
          powers: {alpha: 1, beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: Cm_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -108.31167841071908
          powers: {beta: 6, aileron: 1}
        - coefficient: -483.35659382342044
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.3068783066153424
          powers: {aileron: 1}
        - coefficient: -13.3360098636101
          powers: {beta: 4, aileron: 1}
        - coefficient: -164.84751451849397
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -25.46232754581416
          powers: {beta: 2, aileron: 1}
        - coefficient: -346.42427836281365
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1643.315203315291
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2348.6905060166273
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 38.1351394730322
          powers: {beta: 4, aileron: 1}
        - coefficient: -200.26510405647875
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -5.807408790567636
          powers: {beta: 2, aileron: 1}
        - coefficient: -632.869011335097
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1781.9008345858624
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -16275.366920460989
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.4954269597517236
          powers: {aileron: 1}
        - coefficient: 87.5101586543045
          powers: {beta: 6, aileron: 1}
        - coefficient: -1509.7962117075324
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 10708.65229774164
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -42008.242622555954
          powers: {alpha: 3, beta: 6, aileron: 1}
      - - coefficient: -0.35253105159846027
          powers: {aileron: 1}
        - coefficient: -75.74946303695324
          powers: {beta: 4, aileron: 1}
        - coefficient: 702.3800919236071
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1576.8599967747627
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 210.28881493981586
          powers: {beta: 2, aileron: 1}
        - coefficient: -32.58204061587728
          powers: {alpha: 1, aileron: 1}
        - coefficient: 174.99304795285056
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -5723.861282217254
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 12433.081828349967
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 47.08509223274593
          powers: {aileron: 1}
        - coefficient: 346.82013695573016
          powers: {beta: 6, aileron: 1}
        - coefficient: -1879.8708811009378
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 2583.934997674911
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 12.695915272846287
          powers: {beta: 4, aileron: 1}
        - coefficient: -16.738044356329347
          powers: {beta: 2, aileron: 1}
        - coefficient: -229.3322907331577
          powers: {alpha: 1, aileron: 1}
        - coefficient: 321.3313128830672
          powers: {alpha: 2, aileron: 1}
        - coefficient: 316.55778723103964
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -99.29742070048529
          powers: {aileron: 1}
        - coefficient: 169.6821658731863
          powers: {alpha: 1, aileron: 1}
        - coefficient: 595.002831334754
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1322.9002848097352
          powers: {alpha: 3, aileron: 1}
        - coefficient: -5.075392692319891
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.8069980202143716
          powers: {beta: 4, aileron: 1}
      - - coefficient: 115.53425715608702
          powers: {aileron: 1}
        - coefficient: -139.55089117612025
          powers: {alpha: 1, aileron: 1}
        - coefficient: -271.13462154686397
          powers: {alpha: 2, aileron: 1}
        - coefficient: 337.8237832787149
          powers: {alpha: 3, aileron: 1}
        - coefficient: 146.13556500556606
          powers: {beta: 2, aileron: 1}
        - coefficient: -31.97881119825374
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -93.30742613824052
          powers: {beta: 4, aileron: 1}
        - coefficient: -703.6515498920304
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1513.8141518168695
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2042.3133253175497
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 3864.0667723847755
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -4213.464431230679
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -6.758557692327127
          powers: {beta: 6, aileron: 1}
      - - coefficient: 23.57294884470161
          powers: {aileron: 1}
        - coefficient: -8.203574913360482
          powers: {alpha: 1, aileron: 1}
        - coefficient: -90.55311413800347
          powers: {alpha: 2, aileron: 1}
        - coefficient: 78.45916241554579
          powers: {alpha: 3, aileron: 1}
        - coefficient: -274.56353116086325
          powers: {beta: 2, aileron: 1}
        - coefficient: 467.77858054542406
          powers: {beta: 4, aileron: 1}
        - coefficient: 569.9046087067705
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -3350.159861993786
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 2380.447155352791
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -312.9914992086409
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1900.3692997025064
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -1346.1501895307626
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -76.94337810957383
          powers: {aileron: 1}
        - coefficient: 14.239216690931892
          powers: {beta: 6, aileron: 1}
        - coefficient: -18.9754019382696
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 5.163112620320465
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 234.13418569036918
          powers: {alpha: 1, aileron: 1}
        - coefficient: -242.97540871805123
          powers: {alpha: 2, aileron: 1}
        - coefficient: 84.8616639669154
          powers: {alpha: 3, aileron: 1}
        - coefficient: 18.531711274386172
          powers: {beta: 4, aileron: 1}
        - coefficient: 495.97399786741613
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1222.8442390646164
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 702.426750868727
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -358.2908862572784
          powers: {beta: 2, aileron: 1}
        - coefficient: 805.4426481064572
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -444.864664443518
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -492.1676761604368
          powers: {beta: 4, aileron: 1}
        - coefficient: 114.34035314712419
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.8903790789877686
          powers: {aileron: 1}
        - coefficient: 741.2326070253328
          powers: {beta: 2, aileron: 1}
        - coefficient: -1209.6603801645838
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 487.21292229490064
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 738.5913970412552
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -395.3930724988844
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 1211.7751372932535
          powers: {beta: 2, aileron: 1}
        - coefficient: -2124.8158175008157
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1162.9448744277845
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -185.31193357843492
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -91.42641105123515
          powers: {aileron: 1}
        - coefficient: 127.8690638281763
          powers: {alpha: 1, aileron: 1}
        - coefficient: -45.25903581795635
          powers: {alpha: 2, aileron: 1}
        - coefficient: -3065.681199926416
          powers: {beta: 6, aileron: 1}
        - coefficient: 4403.2134722317205
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -1570.8185864309005
          powers: {alpha: 2, beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: Cm_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 108.31167841071908
          powers: {beta: 6, aileron: 1}
        - coefficient: 483.35659382342044
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 0.3068783066153424
          powers: {aileron: 1}
        - coefficient: 13.3360098636101
          powers: {beta: 4, aileron: 1}
        - coefficient: 164.84751451849397
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 25.46232754581416
          powers: {beta: 2, aileron: 1}
        - coefficient: 346.42427836281365
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1643.315203315291
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2348.6905060166273
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -38.1351394730322
          powers: {beta: 4, aileron: 1}
        - coefficient: 200.26510405647875
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 5.807408790567636
          powers: {beta: 2, aileron: 1}
        - coefficient: 632.869011335097
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1781.9008345858624
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 16275.366920460989
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.4954269597517236
          powers: {aileron: 1}
        - coefficient: -87.5101586543045
          powers: {beta: 6, aileron: 1}
        - coefficient: 1509.7962117075324
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -10708.65229774164
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 42008.242622555954
          powers: {alpha: 3, beta: 6, aileron: 1}
      - - coefficient: 0.35253105159846027
          powers: {aileron: 1}
        - coefficient: 75.74946303695324
          powers: {beta: 4, aileron: 1}
        - coefficient: -702.3800919236071
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1576.8599967747627
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -210.28881493981586
          powers: {beta: 2, aileron: 1}
        - coefficient: 32.58204061587728
          powers: {alpha: 1, aileron: 1}
        - coefficient: -174.99304795285056
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 5723.861282217254
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -12433.081828349967
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -47.08509223274593
          powers: {aileron: 1}
        - coefficient: -346.82013695573016
          powers: {beta: 6, aileron: 1}
        - coefficient: 1879.8708811009378
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -2583.934997674911
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -12.695915272846287
          powers: {beta: 4, aileron: 1}
        - coefficient: 16.738044356329347
          powers: {beta: 2, aileron: 1}
        - coefficient: 229.3322907331577
          powers: {alpha: 1, aileron: 1}
        - coefficient: -321.3313128830672
          powers: {alpha: 2, aileron: 1}
        - coefficient: -316.55778723103964
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 99.29742070048529
          powers: {aileron: 1}
        - coefficient: -169.6821658731863
          powers: {alpha: 1, aileron: 1}
        - coefficient: -595.002831334754
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1322.9002848097352
          powers: {alpha: 3, aileron: 1}
        - coefficient: 5.075392692319891
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.8069980202143716
          powers: {beta: 4, aileron: 1}
      - - coefficient: -115.53425715608702
          powers: {aileron: 1}
        - coefficient: 139.55089117612025
          powers: {alpha: 1, aileron: 1}
        - coefficient: 271.13462154686397
          powers: {alpha: 2, aileron: 1}
        - coefficient: -337.8237832787149
          powers: {alpha: 3, aileron: 1}
        - coefficient: -146.13556500556606
          powers: {beta: 2, aileron: 1}
        - coefficient: 31.97881119825374
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 93.30742613824052
          powers: {beta: 4, aileron: 1}
        - coefficient: 703.6515498920304
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1513.8141518168695
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2042.3133253175497
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -3864.0667723847755
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 4213.464431230679
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 6.758557692327127
          powers: {beta: 6, aileron: 1}
      - - coefficient: -23.57294884470161
          powers: {aileron: 1}
        - coefficient: 8.203574913360482
          powers: {alpha: 1, aileron: 1}
        - coefficient: 90.55311413800347
          powers: {alpha: 2, aileron: 1}
        - coefficient: -78.45916241554579
          powers: {alpha: 3, aileron: 1}
        - coefficient: 274.56353116086325
          powers: {beta: 2, aileron: 1}
        - coefficient: -467.77858054542406
          powers: {beta: 4, aileron: 1}
        - coefficient: -569.9046087067705
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 3350.159861993786
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -2380.447155352791
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 312.9914992086409
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1900.3692997025064
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 1346.1501895307626
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 76.94337810957383
          powers: {aileron: 1}
        - coefficient: -14.239216690931892
          powers: {beta: 6, aileron: 1}
        - coefficient: 18.9754019382696
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -5.163112620320465
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -234.13418569036918
          powers: {alpha: 1, aileron: 1}
        - coefficient: 242.97540871805123
          powers: {alpha: 2, aileron: 1}
        - coefficient: -84.8616639669154
          powers: {alpha: 3, aileron: 1}
        - coefficient: -18.531711274386172
          powers: {beta: 4, aileron: 1}
        - coefficient: -495.97399786741613
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1222.8442390646164
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -702.426750868727
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 358.2908862572784
          powers: {beta: 2, aileron: 1}
        - coefficient: -805.4426481064572
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 444.864664443518
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 492.1676761604368
          powers: {beta: 4, aileron: 1}
        - coefficient: -114.34035314712419
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.8903790789877686
          powers: {aileron: 1}
        - coefficient: -741.2326070253328
          powers: {beta: 2, aileron: 1}
        - coefficient: 1209.6603801645838
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -487.21292229490064
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -738.5913970412552
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 395.3930724988844
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -1211.7751372932535
          powers: {beta: 2, aileron: 1}
        - coefficient: 2124.8158175008157
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1162.9448744277845
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 185.31193357843492
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 91.42641105123515
          powers: {aileron: 1}
        - coefficient: -127.8690638281763
          powers: {alpha: 1, aileron: 1}
        - coefficient: 45.25903581795635
          powers: {alpha: 2, aileron: 1}
        - coefficient: 3065.681199926416
          powers: {beta: 6, aileron: 1}
        - coefficient: -4403.2134722317205
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 1570.8185864309005
          powers: {alpha: 2, beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: Cm_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 11.887923167890088
          powers: {beta: 1, aileron: 1}
        - coefficient: -22.016130602584244
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 10.128200766496198
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -376.062819868508
          powers: {beta: 5, aileron: 1}
        - coefficient: 588.8541110010274
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -226.86466333170245
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2.230706608023636
          powers: {beta: 1, aileron: 1}
        - coefficient: -63.75948671381836
          powers: {beta: 3, aileron: 1}
        - coefficient: 41.5069838140883
          powers: {alpha: 1, beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3173325912716963, 0.3173325912716963]
      scale: 1.0
    - kind: blended
      name: Cm_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -1.5278110509667073
          powers: {beta: 4, aileron: 1}
        - coefficient: -32.01456752040003
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -13.185310342784097
          powers: {beta: 2, aileron: 1}
        - coefficient: -32.40599004480217
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.13000972311116904
          powers: {aileron: 1}
      - - coefficient: 10.684812406451769
          powers: {beta: 2, aileron: 1}
        - coefficient: -114.64866078542444
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.10757216395645364
          powers: {aileron: 1}
        - coefficient: 1215.5832575676038
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 3.8506250510381324
          powers: {beta: 4, aileron: 1}
      - - coefficient: -20.71293996872498
          powers: {beta: 2, aileron: 1}
        - coefficient: 7.925618453874617
          powers: {beta: 6, aileron: 1}
        - coefficient: -45.78635272874293
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: -0.04601366202034382
          powers: {aileron: 1}
        - coefficient: 53.473342982568774
          powers: {beta: 2, aileron: 1}
        - coefficient: -231.12482953897592
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 259.96073580375827
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.13346360148708003
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.3914703255440586
          powers: {aileron: 1}
      - - coefficient: 0.834973608120245
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.7594470142857577
          powers: {aileron: 1}
        - coefficient: 5.084606766414617
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 1.7990018456130448
          powers: {beta: 4, aileron: 1}
        - coefficient: -14.200613422554406
          powers: {aileron: 1}
        - coefficient: 33.51776185459726
          powers: {alpha: 1, aileron: 1}
        - coefficient: -19.81747930459346
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 43.76746959331355
          powers: {beta: 2, aileron: 1}
        - coefficient: -95.51950828370876
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 11.62021266286429
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 42.43800448441519
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -21.124106228531932
          powers: {aileron: 1}
        - coefficient: 72.70308998308828
          powers: {alpha: 1, aileron: 1}
        - coefficient: -191.65723753833146
          powers: {beta: 4, aileron: 1}
        - coefficient: 485.8760431324941
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -296.7022214537769
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -82.20421448406172
          powers: {alpha: 2, aileron: 1}
        - coefficient: 30.648597675394775
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.5674070498972706
          powers: {beta: 6, aileron: 1}
      - - coefficient: 1253.20377087031
          powers: {beta: 4, aileron: 1}
        - coefficient: -2035.2672594629487
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -874.1970345025021
          powers: {beta: 2, aileron: 1}
        - coefficient: 1471.3596784779593
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -611.5660292797173
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 11.468993960050298
          powers: {aileron: 1}
        - coefficient: -21.600315378773615
          powers: {alpha: 1, aileron: 1}
        - coefficient: 10.055178313924525
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1385.375213786902
          powers: {beta: 6, aileron: 1}
        - coefficient: 3729.7260819750813
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -3324.6449801553667
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 982.9024155751437
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 804.6011863772001
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -1334.2280068421198
          powers: {beta: 2, aileron: 1}
        - coefficient: 3033.029987306581
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2224.4478882167023
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 526.415043177453
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 121.36043699573901
          powers: {beta: 4, aileron: 1}
        - coefficient: -306.9466823218766
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 147.45209347679184
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -4.425419646070412
          powers: {aileron: 1}
        - coefficient: 3.2869190316747363
          powers: {alpha: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: Cm_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 1.5278110509667073
          powers: {beta: 4, aileron: 1}
        - coefficient: 32.01456752040003
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 13.185310342784097
          powers: {beta: 2, aileron: 1}
        - coefficient: 32.40599004480217
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.13000972311116904
          powers: {aileron: 1}
      - - coefficient: -10.684812406451769
          powers: {beta: 2, aileron: 1}
        - coefficient: 114.64866078542444
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.10757216395645364
          powers: {aileron: 1}
        - coefficient: -1215.5832575676038
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -3.8506250510381324
          powers: {beta: 4, aileron: 1}
      - - coefficient: 20.71293996872498
          powers: {beta: 2, aileron: 1}
        - coefficient: -7.925618453874617
          powers: {beta: 6, aileron: 1}
        - coefficient: 45.78635272874293
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: 0.04601366202034382
          powers: {aileron: 1}
        - coefficient: -53.473342982568774
          powers: {beta: 2, aileron: 1}
        - coefficient: 231.12482953897592
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -259.96073580375827
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.13346360148708003
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.3914703255440586
          powers: {aileron: 1}
      - - coefficient: -0.834973608120245
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.7594470142857577
          powers: {aileron: 1}
        - coefficient: -5.084606766414617
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -1.7990018456130448
          powers: {beta: 4, aileron: 1}
        - coefficient: 14.200613422554406
          powers: {aileron: 1}
        - coefficient: -33.51776185459726
          powers: {alpha: 1, aileron: 1}
        - coefficient: 19.81747930459346
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -43.76746959331355
          powers: {beta: 2, aileron: 1}
        - coefficient: 95.51950828370876
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -11.62021266286429
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -42.43800448441519
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 21.124106228531932
          powers: {aileron: 1}
        - coefficient: -72.70308998308828
          powers: {alpha: 1, aileron: 1}
        - coefficient: 191.65723753833146
          powers: {beta: 4, aileron: 1}
        - coefficient: -485.8760431324941
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 296.7022214537769
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 82.20421448406172
          powers: {alpha: 2, aileron: 1}
        - coefficient: -30.648597675394775
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.5674070498972706
          powers: {beta: 6, aileron: 1}
      - - coefficient: -1253.20377087031
          powers: {beta: 4, aileron: 1}
        - coefficient: 2035.2672594629487
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 874.1970345025021
          powers: {beta: 2, aileron: 1}
        - coefficient: -1471.3596784779593
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 611.5660292797173
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -11.468993960050298
          powers: {aileron: 1}
        - coefficient: 21.600315378773615
          powers: {alpha: 1, aileron: 1}
        - coefficient: -10.055178313924525
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1385.375213786902
          powers: {beta: 6, aileron: 1}
        - coefficient: -3729.7260819750813
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 3324.6449801553667
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -982.9024155751437
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -804.6011863772001
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 1334.2280068421198
          powers: {beta: 2, aileron: 1}
        - coefficient: -3033.029987306581
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2224.4478882167023
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -526.415043177453
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -121.36043699573901
          powers: {beta: 4, aileron: 1}
        - coefficient: 306.9466823218766
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -147.45209347679184
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 4.425419646070412
          powers: {aileron: 1}
        - coefficient: -3.2869190316747363
          powers: {alpha: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: polynomial
      name: Cm_rudder+-10sat
      terms:
      - coefficient: -3.518696526312925
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -1.0144134538495093
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -22.081776423752764
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: 4.245526151216306
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 21.06830472921104
        powers: {alpha: 5, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: polynomial
      name: Cm_rudder+-10pos
      terms:
      - coefficient: -0.14444821285961115
        powers: {rudder: 1}
      - coefficient: 18.56205111872745
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -20.656552499715207
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 4.790033803556527
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: -5.281105625411789
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: 19.487962844468875
        powers: {alpha: 3, rudder: 1}
      - coefficient: 23.84069054222765
        powers: {alpha: 7, rudder: 1}
      - coefficient: -97.19638841271743
        powers: {alpha: 6, rudder: 1}
      - coefficient: 143.59233949199063
        powers: {alpha: 5, rudder: 1}
      - coefficient: -89.92461720810611
        powers: {alpha: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: polynomial
      name: Cm_rudder+-10neg
      terms:
      - coefficient: 0.14444821285961115
        powers: {rudder: 1}
      - coefficient: -18.56205111872745
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 20.656552499715207
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -4.790033803556527
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 5.281105625411789
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -19.487962844468875
        powers: {alpha: 3, rudder: 1}
      - coefficient: -23.84069054222765
        powers: {alpha: 7, rudder: 1}
      - coefficient: 97.19638841271743
        powers: {alpha: 6, rudder: 1}
      - coefficient: -143.59233949199063
        powers: {alpha: 5, rudder: 1}
      - coefficient: 89.92461720810611
        powers: {alpha: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: polynomial
      name: Cm_rudder+-30sat
      terms:
      - coefficient: -0.28987281739288917
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -0.4237256520350745
        powers: {beta: 3, rudder: 1}
      - coefficient: 14.360099126924323
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: -20.03503637373232
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: -15.016603164339854
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: 0.5049140036466236
        powers: {alpha: 1, beta: 1, rudder: 1}
      - coefficient: 20.948054354687237
        powers: {alpha: 3, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.4759988869075444, 0.4759988869075444]
      scale: 1.0
    - kind: polynomial
      name: Cm_rudder+-30pos
      terms:
      - coefficient: -4.930023609280441
        powers: {alpha: 7, rudder: 1}
      - coefficient: 2.5142349387361103
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 0.14623899506796365
        powers: {rudder: 1}
      - coefficient: -37.176270993999346
        powers: {alpha: 5, rudder: 1}
      - coefficient: -1.4037773909589433
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: -6.993517607389187
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.900394514313016
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: -2.3472263324684395
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 22.625913278498384
        powers: {alpha: 6, rudder: 1}
      - coefficient: 26.351979400845416
        powers: {alpha: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02379994434537722, 0.49979883125292157]
      scale: 1.0
    - kind: polynomial
      name: Cm_rudder+-30neg
      terms:
      - coefficient: 4.930023609280441
        powers: {alpha: 7, rudder: 1}
      - coefficient: -2.5142349387361103
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -0.14623899506796365
        powers: {rudder: 1}
      - coefficient: 37.176270993999346
        powers: {alpha: 5, rudder: 1}
      - coefficient: 1.4037773909589433
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: 6.993517607389187
        powers: {alpha: 3, rudder: 1}
      - coefficient: -0.900394514313016
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 2.3472263324684395
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -22.625913278498384
        powers: {alpha: 6, rudder: 1}
      - coefficient: -26.351979400845416
        powers: {alpha: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: blended
      name: Cm_q_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -14.78063045945237
          powers: {q_hat: 1}
        - coefficient: 215.54779186663998
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: 11.680619216969626
          powers: {q_hat: 1}
        - coefficient: 1097.2513962742025
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -701.6284646618151
          powers: {q_hat: 1}
        - coefficient: 46934.54039570669
          powers: {q_hat: 2}
        - coefficient: 387772.9517529339
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 1786719.8064021997
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 5132.202897348672
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -11235.212366264204
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 12988.397212659518
          powers: {q_hat: 3}
        - coefficient: 3599106.1530234674
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -47931001.14069078
          powers: {alpha: 2, q_hat: 3}
        - coefficient: 109482498.13464366
          powers: {alpha: 3, q_hat: 3}
      - - coefficient: -371.17628540463113
          powers: {q_hat: 1}
        - coefficient: -1352343.920269386
          powers: {q_hat: 2}
        - coefficient: 2383.6784834541745
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 6965116.228645474
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -10372324.122304324
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -2415.631774725633
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -20233.676979286665
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: 2891.52049806623
          powers: {q_hat: 1}
        - coefficient: 99226.79645958677
          powers: {q_hat: 2}
        - coefficient: 763518.8113033457
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -3638.1541215992625
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -16638.02638909695
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -2773981.455583516
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 1853496.9936671068
          powers: {alpha: 3, q_hat: 2}
        - coefficient: 27603.834601773593
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -526.9785701783677
          powers: {q_hat: 1}
        - coefficient: 673.9844952297478
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 287657.09402380063
          powers: {q_hat: 2}
        - coefficient: -988824.031973617
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 1117016.8950350552
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -410755.91181337077
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -67.44021736372831
          powers: {q_hat: 1}
        - coefficient: 37.97703988854696
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -32.57935058038439
          powers: {q_hat: 1}
      - - coefficient: -32.586305143147186
          powers: {q_hat: 1}
      - - coefficient: -32.58295104165542
          powers: {q_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
    Cn:
    - kind: blended
      name: Cn_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.2117397167601235
          powers: {beta: 1}
        - coefficient: -0.2348978078899685
          powers: {beta: 3}
      - - coefficient: 0.0035785713910892803
          powers: {beta: 1}
        - coefficient: -0.6321283074041815
          powers: {beta: 3}
        - coefficient: -1.2232176728034443
          powers: {alpha: 1, beta: 1}
        - coefficient: 1.4039878701557367
          powers: {beta: 5}
        - coefficient: 13.58049068179699
          powers: {alpha: 1, beta: 5}
        - coefficient: 6.760628888215882
          powers: {alpha: 2, beta: 1}
        - coefficient: 69.87809236839037
          powers: {alpha: 2, beta: 5}
      - - coefficient: 2.3191078895365353
          powers: {beta: 1}
        - coefficient: 1.981070566219834
          powers: {beta: 3}
        - coefficient: -16.251779209827447
          powers: {alpha: 1, beta: 1}
        - coefficient: -88.19260667645365
          powers: {alpha: 1, beta: 3}
        - coefficient: 83.72432357365683
          powers: {alpha: 2, beta: 1}
        - coefficient: 444.40675288158246
          powers: {alpha: 2, beta: 3}
        - coefficient: 207.93904995502277
          powers: {alpha: 3, beta: 1}
        - coefficient: -11.703334237366164
          powers: {beta: 5}
        - coefficient: 79.12201863189601
          powers: {alpha: 1, beta: 5}
        - coefficient: -335.0278594888833
          powers: {alpha: 2, beta: 5}
        - coefficient: 1368.572612967714
          powers: {alpha: 3, beta: 5}
        - coefficient: -3229.746302233652
          powers: {alpha: 3, beta: 3}
        - coefficient: 8.297243103146751e-14
          powers: {beta: 4}
        - coefficient: -1.5682137706961247e-13
          powers: {beta: 6}
      - - coefficient: -7.402652336603797
          powers: {beta: 1}
        - coefficient: -7.787569098481021
          powers: {alpha: 1, beta: 1}
        - coefficient: 39.73364802502708
          powers: {beta: 3}
        - coefficient: 60.29577542873456
          powers: {alpha: 1, beta: 3}
        - coefficient: 6.828386250561536
          powers: {beta: 5}
        - coefficient: -39.05376297609479
          powers: {alpha: 1, beta: 5}
        - coefficient: 43.604938243851
          powers: {alpha: 2, beta: 1}
        - coefficient: -384.7725781209218
          powers: {alpha: 2, beta: 5}
        - coefficient: -66.22701631082825
          powers: {alpha: 2, beta: 3}
        - coefficient: 100.16244758430456
          powers: {alpha: 3, beta: 1}
        - coefficient: 1142.0718545752482
          powers: {alpha: 3, beta: 5}
        - coefficient: -1013.3319395829475
          powers: {alpha: 3, beta: 3}
        - coefficient: -1.5405510632764474e-13
          powers: {beta: 4}
        - coefficient: 2.920605218556089e-13
          powers: {beta: 6}
      - - coefficient: -7.3633435964568825
          powers: {beta: 1}
        - coefficient: 8.901394066298742
          powers: {alpha: 1, beta: 1}
        - coefficient: 30.308799744812823
          powers: {beta: 3}
        - coefficient: -19.397938814624627
          powers: {alpha: 1, beta: 3}
        - coefficient: 17.806648377818973
          powers: {beta: 5}
        - coefficient: -23.46839332861009
          powers: {alpha: 1, beta: 5}
        - coefficient: 30.48968564738894
          powers: {alpha: 2, beta: 3}
        - coefficient: -273.69844530709565
          powers: {alpha: 2, beta: 5}
        - coefficient: 469.4654889357487
          powers: {alpha: 3, beta: 5}
        - coefficient: 3.4717072230897696
          powers: {alpha: 2, beta: 1}
        - coefficient: 11.243693153122361
          powers: {alpha: 3, beta: 1}
        - coefficient: -192.30753794932284
          powers: {alpha: 3, beta: 3}
      - - coefficient: 10.910707662713252
          powers: {beta: 3}
        - coefficient: -1.5913370069318442
          powers: {beta: 1}
        - coefficient: -1.7285601931307892
          powers: {alpha: 1, beta: 1}
        - coefficient: 18.929966497190648
          powers: {beta: 5}
        - coefficient: 11.537103068400313
          powers: {alpha: 2, beta: 1}
        - coefficient: -7.096834635978473
          powers: {alpha: 1, beta: 3}
        - coefficient: -12.488984034393406
          powers: {alpha: 2, beta: 3}
        - coefficient: -24.907357355626754
          powers: {alpha: 1, beta: 5}
        - coefficient: -107.39944635960352
          powers: {alpha: 2, beta: 5}
        - coefficient: 157.36066920363652
          powers: {alpha: 3, beta: 5}
        - coefficient: -8.546363352180041
          powers: {alpha: 3, beta: 1}
      - - coefficient: 9.629141189462
          powers: {beta: 3}
        - coefficient: -18.785356114794723
          powers: {beta: 5}
        - coefficient: 34.90532622871593
          powers: {alpha: 1, beta: 5}
        - coefficient: -22.160348413988636
          powers: {alpha: 1, beta: 3}
        - coefficient: 11.892343046445891
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.07475443781144511
          powers: {beta: 1}
        - coefficient: 1.8192039108871685
          powers: {alpha: 3, beta: 3}
        - coefficient: -4.734836836906082
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.06251007715756185
          powers: {alpha: 1, beta: 1}
        - coefficient: -13.237565480349025
          powers: {alpha: 3, beta: 5}
      - - coefficient: 27.051627528702603
          powers: {beta: 5}
        - coefficient: 3.0166933380995187
          powers: {beta: 1}
        - coefficient: -8.909018022515133
          powers: {alpha: 1, beta: 1}
        - coefficient: 8.788932747480017
          powers: {alpha: 2, beta: 1}
        - coefficient: -2.9225130570358395
          powers: {alpha: 3, beta: 1}
        - coefficient: -22.77655584306827
          powers: {beta: 3}
        - coefficient: 52.03718142142152
          powers: {alpha: 1, beta: 3}
        - coefficient: -33.17056637753853
          powers: {alpha: 2, beta: 3}
        - coefficient: 4.092322096133068
          powers: {alpha: 3, beta: 3}
        - coefficient: -56.086641609205806
          powers: {alpha: 1, beta: 5}
        - coefficient: 27.246958906072923
          powers: {alpha: 2, beta: 5}
        - coefficient: 1.6995126751422067
          powers: {alpha: 3, beta: 5}
        - coefficient: -3.888317279630768e-10
          powers: {beta: 2}
        - coefficient: 8.111305126196228e-10
          powers: {alpha: 1, beta: 2}
        - coefficient: -4.2039713836818735e-10
          powers: {alpha: 2, beta: 2}
        - coefficient: 6.306165407122575e-10
          powers: {beta: 4}
        - coefficient: -1.305138909672372e-09
          powers: {alpha: 1, beta: 4}
        - coefficient: 6.704277422664166e-10
          powers: {alpha: 2, beta: 4}
      - - coefficient: -1.8142293355910204
          powers: {beta: 5}
        - coefficient: -63.18560254750639
          powers: {alpha: 1, beta: 5}
        - coefficient: 112.98383882244397
          powers: {alpha: 2, beta: 5}
        - coefficient: -8.953828294956468
          powers: {beta: 1}
        - coefficient: 15.761354583760163
          powers: {alpha: 1, beta: 1}
        - coefficient: -6.563734996133247
          powers: {alpha: 2, beta: 1}
        - coefficient: 20.46190723971456
          powers: {beta: 3}
        - coefficient: 1.2227917560819141
          powers: {alpha: 1, beta: 3}
        - coefficient: -48.633266872464255
          powers: {alpha: 2, beta: 3}
        - coefficient: -49.14271172683295
          powers: {alpha: 3, beta: 5}
        - coefficient: 27.956417864000358
          powers: {alpha: 3, beta: 3}
        - coefficient: -0.35353669323564807
          powers: {alpha: 3, beta: 1}
        - coefficient: 1.9641836406723339e-10
          powers: {beta: 6}
        - coefficient: -1.6564710520038912e-10
          powers: {alpha: 1, beta: 6}
        - coefficient: -9.19550770077159e-11
          powers: {beta: 4}
        - coefficient: 7.80155323934468e-11
          powers: {alpha: 1, beta: 4}
      - - coefficient: -365.73185356560236
          powers: {beta: 5}
        - coefficient: -45.274647476167786
          powers: {beta: 1}
        - coefficient: 298.83811989613855
          powers: {beta: 3}
        - coefficient: -689.7911201962714
          powers: {alpha: 1, beta: 3}
        - coefficient: 106.79110453532344
          powers: {alpha: 1, beta: 1}
        - coefficient: -82.51666757869707
          powers: {alpha: 2, beta: 1}
        - coefficient: 835.0204019117274
          powers: {alpha: 1, beta: 5}
        - coefficient: -623.8791737620845
          powers: {alpha: 2, beta: 5}
        - coefficient: 521.2616133989159
          powers: {alpha: 2, beta: 3}
        - coefficient: -128.29766590634554
          powers: {alpha: 3, beta: 3}
        - coefficient: 20.76624051618273
          powers: {alpha: 3, beta: 1}
        - coefficient: 151.86201187934782
          powers: {alpha: 3, beta: 5}
        - coefficient: 1.8955014684605704e-12
          powers: {beta: 4}
        - coefficient: -8.53329934671574e-13
          powers: {beta: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: Cn_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -2.829215333905382
          powers: {aileron: 1}
        - coefficient: 4.975403222981411
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.186771763833035
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -16.344305767391795
          powers: {aileron: 1}
        - coefficient: 24.338418808910596
          powers: {alpha: 1, aileron: 1}
        - coefficient: -9.101651151025765
          powers: {alpha: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: Cn_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -3.2737777725304835
          powers: {beta: 5, aileron: 1}
        - coefficient: -27.587973167979793
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.6929785071906193
          powers: {beta: 3, aileron: 1}
        - coefficient: 14.102761920883195
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 193.3874518245021
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4.632260112678624
          powers: {beta: 5, aileron: 1}
        - coefficient: -50.26487095826281
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -9.302159434886809
          powers: {beta: 3, aileron: 1}
        - coefficient: 37.23675035727967
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -0.13374045474445487
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.1639796971977737
          powers: {beta: 3, aileron: 1}
        - coefficient: -2.9654333157234842
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 0.4177060982716983
          powers: {beta: 1, aileron: 1}
      - - coefficient: -1.270627484673521
          powers: {beta: 1, aileron: 1}
        - coefficient: -28.24022938924786
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 122.12164830032441
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -124.58204892116746
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 142.9335617771907
          powers: {beta: 3, aileron: 1}
        - coefficient: -418.7731324898807
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 11.183290598810709
          powers: {beta: 1, aileron: 1}
        - coefficient: 29.70230004710403
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -123.94537762282704
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 87.02631469936
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -238.04589965058102
          powers: {beta: 5, aileron: 1}
        - coefficient: 696.6188671871423
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -512.7475417089832
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 308.59019173972894
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -63.68008748591726
          powers: {beta: 1, aileron: 1}
        - coefficient: 182.19256068985595
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -176.4214789037624
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 58.175361820238486
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -86.67588778532487
          powers: {beta: 3, aileron: 1}
        - coefficient: -197.13335824222824
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 706.2621630809136
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -428.55217529218845
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 254.45851253892295
          powers: {beta: 5, aileron: 1}
        - coefficient: 66.02278748233078
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -994.0527684346672
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 682.4656944746587
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 502.65527292109067
          powers: {beta: 1, aileron: 1}
        - coefficient: -1174.4499516911803
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -375.69919437573094
          powers: {beta: 3, aileron: 1}
        - coefficient: 1330.020314491676
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1363.1117728059423
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 882.7178464255595
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -207.5316426269862
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 418.89916136574806
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -1034.6776458026977
          powers: {beta: 5, aileron: 1}
        - coefficient: 1634.417919476081
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -629.9064351548786
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 511.3890981049783
          powers: {beta: 1, aileron: 1}
        - coefficient: 3539.2745968199283
          powers: {beta: 3, aileron: 1}
        - coefficient: -7107.594905016962
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -8437.35243516592
          powers: {beta: 5, aileron: 1}
        - coefficient: -1401.65441702693
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1236.1373153900743
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4641.548666845161
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -982.8579936726344
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 18008.561818537233
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -12711.669058793508
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2967.7314334666776
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -350.6446123994697
          powers: {alpha: 3, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: Cn_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 3.2737777725304835
          powers: {beta: 5, aileron: 1}
        - coefficient: 27.587973167979793
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.6929785071906193
          powers: {beta: 3, aileron: 1}
        - coefficient: -14.102761920883195
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -193.3874518245021
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -4.632260112678624
          powers: {beta: 5, aileron: 1}
        - coefficient: 50.26487095826281
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 9.302159434886809
          powers: {beta: 3, aileron: 1}
        - coefficient: -37.23675035727967
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 0.13374045474445487
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.1639796971977737
          powers: {beta: 3, aileron: 1}
        - coefficient: 2.9654333157234842
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -0.4177060982716983
          powers: {beta: 1, aileron: 1}
      - - coefficient: 1.270627484673521
          powers: {beta: 1, aileron: 1}
        - coefficient: 28.24022938924786
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -122.12164830032441
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 124.58204892116746
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -142.9335617771907
          powers: {beta: 3, aileron: 1}
        - coefficient: 418.7731324898807
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -11.183290598810709
          powers: {beta: 1, aileron: 1}
        - coefficient: -29.70230004710403
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 123.94537762282704
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -87.02631469936
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 238.04589965058102
          powers: {beta: 5, aileron: 1}
        - coefficient: -696.6188671871423
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 512.7475417089832
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -308.59019173972894
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 63.68008748591726
          powers: {beta: 1, aileron: 1}
        - coefficient: -182.19256068985595
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 176.4214789037624
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -58.175361820238486
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 86.67588778532487
          powers: {beta: 3, aileron: 1}
        - coefficient: 197.13335824222824
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -706.2621630809136
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 428.55217529218845
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -254.45851253892295
          powers: {beta: 5, aileron: 1}
        - coefficient: -66.02278748233078
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 994.0527684346672
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -682.4656944746587
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -502.65527292109067
          powers: {beta: 1, aileron: 1}
        - coefficient: 1174.4499516911803
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 375.69919437573094
          powers: {beta: 3, aileron: 1}
        - coefficient: -1330.020314491676
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1363.1117728059423
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -882.7178464255595
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 207.5316426269862
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -418.89916136574806
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1034.6776458026977
          powers: {beta: 5, aileron: 1}
        - coefficient: -1634.417919476081
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 629.9064351548786
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -511.3890981049783
          powers: {beta: 1, aileron: 1}
        - coefficient: -3539.2745968199283
          powers: {beta: 3, aileron: 1}
        - coefficient: 7107.594905016962
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 8437.35243516592
          powers: {beta: 5, aileron: 1}
        - coefficient: 1401.65441702693
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1236.1373153900743
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4641.548666845161
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 982.8579936726344
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -18008.561818537233
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 12711.669058793508
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -2967.7314334666776
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 350.6446123994697
          powers: {alpha: 3, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: Cn_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - []
      - []
      - []
      - - coefficient: 0.021406418990820793
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.09347131221323526
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.014194894716634874
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.005776095264016548
          powers: {aileron: 1}
      - - coefficient: -0.02790999493999831
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.008830788402878188
          powers: {aileron: 1}
      - - coefficient: 2.462164094976613
          powers: {aileron: 1}
        - coefficient: -4.3358744384426275
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.908774798294462
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -1.1663094994396943
          powers: {aileron: 1}
        - coefficient: 0.8714258617424756
          powers: {alpha: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3173325912716963, 0.3173325912716963]
      scale: 1.0
    - kind: blended
      name: Cn_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 4.037082649165418
          powers: {beta: 5, aileron: 1}
        - coefficient: 52.80318816991141
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 250.14371235581572
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 480.5978023969433
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -3.222263731830762
          powers: {beta: 5, aileron: 1}
        - coefficient: 34.39854717761841
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.20776885271718804
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.6714956979958007
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -9.52705971349007
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -2.1432239230476955
          powers: {beta: 5, aileron: 1}
        - coefficient: 27.59757935432139
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.8983356560569475
          powers: {beta: 3, aileron: 1}
      - - coefficient: -18.4132906657399
          powers: {beta: 5, aileron: 1}
        - coefficient: 74.03626907071728
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -79.0268893467392
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1.0513960828082198
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.8495782549385422
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 0.4708045484794676
          powers: {beta: 5, aileron: 1}
      - - coefficient: 0.3938197157875865
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.6496028813838445
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.3962233323327469
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -5.022677535952325
          powers: {beta: 3, aileron: 1}
        - coefficient: 20.49903079622186
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -22.33204062619177
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 8.788956343889675
          powers: {beta: 3, aileron: 1}
        - coefficient: -11.277420328201645
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -12.437335882636331
          powers: {beta: 1, aileron: 1}
        - coefficient: 33.49101304833281
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -22.760040216111435
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 64.99712985331043
          powers: {beta: 5, aileron: 1}
        - coefficient: -217.28124199560943
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 208.03032670235578
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -43.54132595554192
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 47.542493020022086
          powers: {beta: 1, aileron: 1}
        - coefficient: -137.31175461731823
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 131.3524134443145
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -41.44253987307773
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -80.36719323052846
          powers: {beta: 3, aileron: 1}
        - coefficient: 430.30969067668576
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -644.721033756632
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -51.79823326488645
          powers: {beta: 5, aileron: 1}
        - coefficient: -219.34596536484537
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 646.3272444505318
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 296.33025099978096
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -377.9677391468304
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -353.4199689031547
          powers: {beta: 1, aileron: 1}
        - coefficient: 857.5683501819002
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -680.2768952281481
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 174.8637079776022
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 926.5970956275705
          powers: {beta: 3, aileron: 1}
        - coefficient: -2675.929618080351
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2500.5197440345214
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -758.8031949547342
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -732.0768247261245
          powers: {beta: 5, aileron: 1}
        - coefficient: 2550.3826220517867
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2699.7306812714714
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 898.5387862784287
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -496.0348363363891
          powers: {beta: 1, aileron: 1}
        - coefficient: 1223.6105539766882
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1001.4644214001081
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 271.3626758302003
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -497.708906025937
          powers: {beta: 3, aileron: 1}
        - coefficient: 832.0595896003798
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -347.9458696679671
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2699.5385692177524
          powers: {beta: 5, aileron: 1}
        - coefficient: -5745.947434468679
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 3983.1314597872224
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -890.0287664185513
          powers: {alpha: 3, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: blended
      name: Cn_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -4.037082649165418
          powers: {beta: 5, aileron: 1}
        - coefficient: -52.80318816991141
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -250.14371235581572
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -480.5978023969433
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 3.222263731830762
          powers: {beta: 5, aileron: 1}
        - coefficient: -34.39854717761841
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.20776885271718804
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.6714956979958007
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 9.52705971349007
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 2.1432239230476955
          powers: {beta: 5, aileron: 1}
        - coefficient: -27.59757935432139
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.8983356560569475
          powers: {beta: 3, aileron: 1}
      - - coefficient: 18.4132906657399
          powers: {beta: 5, aileron: 1}
        - coefficient: -74.03626907071728
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 79.0268893467392
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1.0513960828082198
          powers: {beta: 3, aileron: 1}
        - coefficient: 1.8495782549385422
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -0.4708045484794676
          powers: {beta: 5, aileron: 1}
      - - coefficient: -0.3938197157875865
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.6496028813838445
          powers: {beta: 1, aileron: 1}
        - coefficient: -1.3962233323327469
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 5.022677535952325
          powers: {beta: 3, aileron: 1}
        - coefficient: -20.49903079622186
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 22.33204062619177
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -8.788956343889675
          powers: {beta: 3, aileron: 1}
        - coefficient: 11.277420328201645
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 12.437335882636331
          powers: {beta: 1, aileron: 1}
        - coefficient: -33.49101304833281
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 22.760040216111435
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -64.99712985331043
          powers: {beta: 5, aileron: 1}
        - coefficient: 217.28124199560943
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -208.03032670235578
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 43.54132595554192
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -47.542493020022086
          powers: {beta: 1, aileron: 1}
        - coefficient: 137.31175461731823
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -131.3524134443145
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 41.44253987307773
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 80.36719323052846
          powers: {beta: 3, aileron: 1}
        - coefficient: -430.30969067668576
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 644.721033756632
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 51.79823326488645
          powers: {beta: 5, aileron: 1}
        - coefficient: 219.34596536484537
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -646.3272444505318
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -296.33025099978096
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 377.9677391468304
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 353.4199689031547
          powers: {beta: 1, aileron: 1}
        - coefficient: -857.5683501819002
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 680.2768952281481
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -174.8637079776022
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -926.5970956275705
          powers: {beta: 3, aileron: 1}
        - coefficient: 2675.929618080351
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2500.5197440345214
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 758.8031949547342
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 732.0768247261245
          powers: {beta: 5, aileron: 1}
        - coefficient: -2550.3826220517867
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2699.7306812714714
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -898.5387862784287
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 496.0348363363891
          powers: {beta: 1, aileron: 1}
        - coefficient: -1223.6105539766882
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1001.4644214001081
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -271.3626758302003
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 497.708906025937
          powers: {beta: 3, aileron: 1}
        - coefficient: -832.0595896003798
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 347.9458696679671
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2699.5385692177524
          powers: {beta: 5, aileron: 1}
        - coefficient: 5745.947434468679
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -3983.1314597872224
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 890.0287664185513
          powers: {alpha: 3, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
    - kind: blended
      name: Cn_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.06558858577562919
          powers: {rudder: 1}
        - coefficient: 0.18156442413359564
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.05422025365391266
          powers: {rudder: 1}
        - coefficient: 0.11932889072225564
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.05899877309846746
          powers: {rudder: 1}
        - coefficient: 0.17831238423476042
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.027625823885752132
          powers: {rudder: 1}
      - - coefficient: -0.02880562474033806
          powers: {rudder: 1}
      - - coefficient: -0.0196405364872882
          powers: {rudder: 1}
      - - coefficient: -0.012439239275075424
          powers: {rudder: 1}
      - - coefficient: 1.2713800815932281
          powers: {rudder: 1}
        - coefficient: -3.001452994966517
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.762799512693355
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.21947330383217686
          powers: {beta: 4, rudder: 1}
      - - coefficient: -26.572374622980387
          powers: {rudder: 1}
        - coefficient: 62.05795170646586
          powers: {alpha: 1, rudder: 1}
        - coefficient: -47.86623185903242
          powers: {alpha: 2, rudder: 1}
        - coefficient: 12.160845562538663
          powers: {alpha: 3, rudder: 1}
        - coefficient: 45.35213035156658
          powers: {beta: 2, rudder: 1}
        - coefficient: -96.63627901473834
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 65.80208396556618
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -14.024932328401416
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 22.189693580479585
          powers: {rudder: 1}
        - coefficient: -35.8702693152228
          powers: {alpha: 1, rudder: 1}
        - coefficient: 14.60305365524813
          powers: {alpha: 2, rudder: 1}
        - coefficient: -53.50932309921115
          powers: {beta: 2, rudder: 1}
        - coefficient: 86.81931241173635
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -35.589235420278776
          powers: {alpha: 2, beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: blended
      name: Cn_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.18313852062256447
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.158513507134337
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.2295052372169749
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.19062834481346316
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.16538736644307206
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.19325116775375822
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.3188312206603879
          powers: {beta: 3, rudder: 1}
      - - coefficient: -6.8979612631320935
          powers: {beta: 5, rudder: 1}
        - coefficient: 7.913216150268261
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -9.314401749362766
          powers: {beta: 1, rudder: 1}
        - coefficient: 37.04578799182481
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -25.22309972212734
          powers: {beta: 3, rudder: 1}
        - coefficient: 65.43643017221497
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -42.84943722325148
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 1.4056022304129208
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -50.16472357412105
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 22.789495636568113
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -773.3321037697586
          powers: {beta: 3, rudder: 1}
        - coefficient: 2355.661322545608
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -2346.724879108168
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 109.24050271447268
          powers: {beta: 1, rudder: 1}
        - coefficient: -360.95813930835914
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 379.6315362692031
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -128.0692150043041
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 763.5627930983413
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 1009.1491136943083
          powers: {beta: 5, rudder: 1}
        - coefficient: -2936.904006813282
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 2831.0822010853517
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -900.7182078185149
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: 864.457052346516
          powers: {beta: 5, rudder: 1}
        - coefficient: -818.4163323198304
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 88.32286173107131
          powers: {beta: 1, rudder: 1}
        - coefficient: 137.44155805749074
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -480.2229938562972
          powers: {beta: 3, rudder: 1}
        - coefficient: -63.44352672254273
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 323.56189226502676
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 17.778982109582838
          powers: {alpha: 2, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
    - kind: blended
      name: Cn_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.18313852062256447
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.158513507134337
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.2295052372169749
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.19062834481346316
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.16538736644307206
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.19325116775375822
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.3188312206603879
          powers: {beta: 3, rudder: 1}
      - - coefficient: 6.8979612631320935
          powers: {beta: 5, rudder: 1}
        - coefficient: -7.913216150268261
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 9.314401749362766
          powers: {beta: 1, rudder: 1}
        - coefficient: -37.04578799182481
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 25.22309972212734
          powers: {beta: 3, rudder: 1}
        - coefficient: -65.43643017221497
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 42.84943722325148
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -1.4056022304129208
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 50.16472357412105
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -22.789495636568113
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 773.3321037697586
          powers: {beta: 3, rudder: 1}
        - coefficient: -2355.661322545608
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 2346.724879108168
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -109.24050271447268
          powers: {beta: 1, rudder: 1}
        - coefficient: 360.95813930835914
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -379.6315362692031
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 128.0692150043041
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -763.5627930983413
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -1009.1491136943083
          powers: {beta: 5, rudder: 1}
        - coefficient: 2936.904006813282
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -2831.0822010853517
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 900.7182078185149
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: -864.457052346516
          powers: {beta: 5, rudder: 1}
        - coefficient: 818.4163323198304
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -88.32286173107131
          powers: {beta: 1, rudder: 1}
        - coefficient: -137.44155805749074
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 480.2229938562972
          powers: {beta: 3, rudder: 1}
        - coefficient: 63.44352672254273
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -323.56189226502676
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -17.778982109582838
          powers: {alpha: 2, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
    - kind: blended
      name: Cn_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.10341134124964763
          powers: {rudder: 1}
        - coefficient: 0.09564152721222698
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.12934457782805991
          powers: {rudder: 1}
        - coefficient: 0.0992894468237683
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.23973564664608768
          powers: {rudder: 1}
        - coefficient: 0.09013856392235127
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.7113908059615308
          powers: {alpha: 1, rudder: 1}
        - coefficient: 22.658255365302516
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -5.090873568686074
          powers: {rudder: 1}
        - coefficient: 16.738451958913355
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.16668011751601808
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.19626842430384317
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -13.635689164924825
          powers: {rudder: 1}
        - coefficient: 52.66434517374801
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.35224251756199115
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.13224482750594863
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -54.17470057557953
          powers: {alpha: 2, rudder: 1}
        - coefficient: -3.2957485671764792
          powers: {beta: 4, rudder: 1}
        - coefficient: 15.147447534585258
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -15.376575057388667
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: 1.2486198314341268
          powers: {rudder: 1}
        - coefficient: -1.8799197937250751
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.11567040976104798
          powers: {rudder: 1}
        - coefficient: -0.18023401514002257
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.3515322779437142
          powers: {beta: 6, rudder: 1}
        - coefficient: -0.48432809486975364
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 0.0021972763782857566
          powers: {beta: 2, rudder: 1}
      - - coefficient: -17.46573814201362
          powers: {rudder: 1}
        - coefficient: 58.88744007277269
          powers: {alpha: 1, rudder: 1}
        - coefficient: 18.724528895475036
          powers: {beta: 2, rudder: 1}
        - coefficient: -64.00738184063341
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 72.38995205577346
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -27.178920110487123
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -66.13379416714375
          powers: {alpha: 2, rudder: 1}
        - coefficient: 24.733149678482892
          powers: {alpha: 3, rudder: 1}
      - - coefficient: 107.79851038608442
          powers: {beta: 2, rudder: 1}
        - coefficient: -285.63182546861236
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 251.73541410582823
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -73.71546790405712
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -159.92289900803223
          powers: {beta: 4, rudder: 1}
        - coefficient: 411.60746303481034
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -352.02928626311007
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 100.03965950957553
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -4.786869804974703
          powers: {rudder: 1}
        - coefficient: 7.612031238044897
          powers: {alpha: 1, rudder: 1}
        - coefficient: -3.025429542202465
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -26.889615749909765
          powers: {beta: 2, rudder: 1}
        - coefficient: 54.32409497435302
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -26.114190263295825
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 37.4936695563168
          powers: {beta: 4, rudder: 1}
        - coefficient: -72.06154513500324
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 33.69778000762151
          powers: {alpha: 2, beta: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.4759988869075444, 0.4759988869075444]
      scale: 1.0
    - kind: blended
      name: Cn_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.0587746414381758
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.07769998908550906
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.05418543691356349
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.3967859931958723
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.5181051737663831
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.17203247411387354
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.07010430156294305
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.09392408526972552
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: -0.05639768626035908
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.07526242516756891
          powers: {beta: 3, rudder: 1}
      - - coefficient: 1.985717410278831
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.2021816325422429
          powers: {beta: 3, rudder: 1}
        - coefficient: -5.810834649266878
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 5.339455563021062
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1.5556037543687178
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -0.17366385046038288
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 414.8440814499643
          powers: {beta: 3, rudder: 1}
        - coefficient: -1162.1233042292604
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 1083.122972571103
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -335.41830331697963
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -59.05532272955389
          powers: {beta: 1, rudder: 1}
        - coefficient: 172.6376503136644
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -166.6835762246782
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 53.07598506913745
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -436.36666833615146
          powers: {beta: 5, rudder: 1}
        - coefficient: 1206.008228348862
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1112.2008280364803
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 341.86189284240464
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: 171.94193890514182
          powers: {beta: 3, rudder: 1}
        - coefficient: -190.48197657020611
          powers: {beta: 5, rudder: 1}
        - coefficient: 140.77370315150227
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -30.68937850120956
          powers: {beta: 1, rudder: 1}
        - coefficient: 22.371978015576076
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -126.45576006541644
          powers: {alpha: 1, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02379994434537722, 0.49979883125292157]
      scale: 1.0
    - kind: blended
      name: Cn_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.0587746414381758
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.07769998908550906
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.05418543691356349
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.3967859931958723
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.5181051737663831
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.17203247411387354
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.07010430156294305
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.09392408526972552
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 0.05639768626035908
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.07526242516756891
          powers: {beta: 3, rudder: 1}
      - - coefficient: -1.985717410278831
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.2021816325422429
          powers: {beta: 3, rudder: 1}
        - coefficient: 5.810834649266878
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -5.339455563021062
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 1.5556037543687178
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 0.17366385046038288
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -414.8440814499643
          powers: {beta: 3, rudder: 1}
        - coefficient: 1162.1233042292604
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -1083.122972571103
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 335.41830331697963
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 59.05532272955389
          powers: {beta: 1, rudder: 1}
        - coefficient: -172.6376503136644
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 166.6835762246782
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -53.07598506913745
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 436.36666833615146
          powers: {beta: 5, rudder: 1}
        - coefficient: -1206.008228348862
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 1112.2008280364803
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -341.86189284240464
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: -171.94193890514182
          powers: {beta: 3, rudder: 1}
        - coefficient: 190.48197657020611
          powers: {beta: 5, rudder: 1}
        - coefficient: -140.77370315150227
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 30.68937850120956
          powers: {beta: 1, rudder: 1}
        - coefficient: -22.371978015576076
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 126.45576006541644
          powers: {alpha: 1, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.02379994434537722]
      scale: 1.0
    - kind: blended
      name: Cn_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 77.98830796630581
          powers: {p_hat: 1}
        - coefficient: 927.9110253782121
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 3992.3866885393013
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 5931.199744157409
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -93.32244290047164
          powers: {p_hat: 1}
        - coefficient: 93.38099202108579
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -4485.206266486111
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -18160.057224741337
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: 230.60207411771566
          powers: {p_hat: 1}
        - coefficient: 194.4953599405717
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -5576.074426846958
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 11775.696267158013
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 4.665113397768071
          powers: {p_hat: 3}
        - coefficient: -143.46002682957035
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 462.29241905442814
          powers: {alpha: 2, p_hat: 3}
      - - coefficient: -20.060301707953105
          powers: {p_hat: 1}
      - - coefficient: 2.0812659755281793
          powers: {p_hat: 1}
      - - coefficient: -7.2613300053478955
          powers: {p_hat: 1}
        - coefficient: -15.311476105761217
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 118.46108693481963
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -125.94525299012659
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 27.6028173317022
          powers: {p_hat: 2}
        - coefficient: -98.3979618093123
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 85.94830667371815
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 1.2966403998450398
          powers: {p_hat: 3}
      - - coefficient: 4.966285447091343
          powers: {p_hat: 1}
        - coefficient: 27.245350043336312
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -90.75743887268824
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 61.649745312485
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 17.16216770589038
          powers: {p_hat: 3}
      - - coefficient: -2830.4847114961435
          powers: {p_hat: 3}
        - coefficient: 7739.267143111508
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -6958.636056796444
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 2055.669334269076
          powers: {alpha: 3, p_hat: 3}
        - coefficient: -0.1663104584894065
          powers: {p_hat: 1}
        - coefficient: 0.13834214148901505
          powers: {p_hat: 2}
      - - coefficient: 6.199103150160221
          powers: {p_hat: 1}
        - coefficient: -11.921684956425777
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 19.311561036088495
          powers: {p_hat: 3}
        - coefficient: 29.750067242648807
          powers: {p_hat: 2}
        - coefficient: -55.37132638195355
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 25.536092796537005
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 5.669039552364097
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -0.08963950364783985
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: 22.514425115357493
          powers: {p_hat: 3}
        - coefficient: 181.640869807076
          powers: {p_hat: 1}
        - coefficient: -415.7519088207657
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 316.78660260802627
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -80.22599471898123
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -207.1694030673663
          powers: {p_hat: 2}
        - coefficient: 307.0644521540652
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -112.15817919946778
          powers: {alpha: 2, p_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      scale: 1.0
    - kind: blended
      name: Cn_r_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.3595059208727365
          powers: {r_hat: 1}
        - coefficient: 33.48694379165277
          powers: {r_hat: 3}
        - coefficient: -0.8592181188652516
          powers: {r_hat: 2}
      - - coefficient: -0.33109336635003606
          powers: {r_hat: 1}
        - coefficient: 56.5504466131002
          powers: {r_hat: 3}
        - coefficient: -0.720445089125481
          powers: {r_hat: 2}
        - coefficient: 455.8005971738703
          powers: {alpha: 1, r_hat: 3}
      - - coefficient: -1.2376723935035285
          powers: {r_hat: 1}
        - coefficient: -226.71634090866735
          powers: {r_hat: 3}
        - coefficient: 2361.005154358087
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -1.6708108274745093
          powers: {r_hat: 2}
        - coefficient: 5.8884815426631905
          powers: {alpha: 1, r_hat: 2}
      - - coefficient: 14.919753170282728
          powers: {r_hat: 1}
        - coefficient: -1223.2491821731512
          powers: {r_hat: 3}
        - coefficient: -120.16376794186799
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 324.7352553901255
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 3759.9661261382744
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 2433.6525269574486
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -11886.21421639877
          powers: {alpha: 3, r_hat: 3}
      - - coefficient: -64.06773461197831
          powers: {r_hat: 1}
        - coefficient: 104.49357293031186
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 291.7757728412836
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -537.5203507304952
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -24.872585543630617
          powers: {r_hat: 3}
      - - coefficient: -16.4170856724027
          powers: {r_hat: 1}
        - coefficient: 26.77004938483264
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 94.52969997930226
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -157.17168344085553
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 2270.876157359382
          powers: {r_hat: 3}
        - coefficient: -8028.712091289537
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 7268.212725853271
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: 10.699094666258633
          powers: {r_hat: 1}
        - coefficient: 705.2714702538314
          powers: {r_hat: 3}
        - coefficient: 58.32989581870476
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -191.71262293058547
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 127.79007832734337
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -7675.90858207793
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 15850.148211532305
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -9174.665304773403
          powers: {alpha: 3, r_hat: 3}
      - - coefficient: -0.25207879463528565
          powers: {r_hat: 1}
        - coefficient: 506.9121753931978
          powers: {r_hat: 3}
        - coefficient: -19.831162398376296
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 34.173938387241
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -506.5467909399568
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -14.375154811856486
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: -23.84512313925735
          powers: {r_hat: 1}
        - coefficient: 2695.1663189477254
          powers: {r_hat: 3}
        - coefficient: 55.51746249614051
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -43.19603157261616
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 11.197739309907307
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -6178.103174040541
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 4679.881197351494
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -1178.169297230041
          powers: {alpha: 3, r_hat: 3}
      - - coefficient: -174.67353026661493
          powers: {r_hat: 3}
        - coefficient: 0.24236653107607017
          powers: {r_hat: 1}
        - coefficient: 181.59687034291775
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -24.608322211246215
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -17.513323862034948
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -0.4461655193403285
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 0.15814350993612
          powers: {alpha: 2, r_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      scale: 1.0
  min_airspeed: 1.0
gravity: {model: constant, g: 32.174}
atmosphere: {model: us1976}
damage:
- name: rudder
  description: 'Rudder Off (DesignSim dC6_damage case 1): bas, ddscale and ddinc increments; surfaces
    lost: rudder; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_rudder_0
      terms:
      - coefficient: -0.004039901214521355
        powers: {}
      validity: {}
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: CX_damage_rudder_1
      terms:
      - coefficient: 0.0685295578003831
        powers: {rudder: 2}
      - coefficient: -0.1525286683277378
        powers: {alpha: 2, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    CY:
    - kind: polynomial
      name: CY_damage_rudder_0
      terms:
      - coefficient: 0.09550454049691101
        powers: {beta: 1}
      validity:
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: CY_damage_rudder_1
      terms:
      - coefficient: -0.1959982054868094
        powers: {r_hat: 1}
      validity:
        r_hat: [-0.112, 0.112]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: CY_damage_rudder_2
      terms:
      - coefficient: -0.22282731939760303
        powers: {r_hat: 1}
      - coefficient: 3363.1293269084567
        powers: {alpha: 6, r_hat: 1}
      - coefficient: 1832.1187712170054
        powers: {alpha: 4, r_hat: 1}
      - coefficient: 1.986445425479115
        powers: {alpha: 1, r_hat: 1}
      - coefficient: -4325.830031626331
        powers: {alpha: 5, r_hat: 1}
      - coefficient: -251.97894923173655
        powers: {alpha: 3, r_hat: 1}
      - coefficient: -6.125194409215527
        powers: {alpha: 2, r_hat: 1}
      - coefficient: 3.4801904451028225e-13
        powers: {alpha: 6, r_hat: 2}
      - coefficient: 2.2885664131300607e-11
        powers: {alpha: 6, r_hat: 3}
      - coefficient: -5.856832372011857e-13
        powers: {alpha: 2, r_hat: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      scale: 1.0
    - kind: polynomial
      name: CY_damage_rudder_3
      terms:
      - coefficient: -0.2692682731721652
        powers: {rudder: 1}
      - coefficient: 0.5741047232907046
        powers: {alpha: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    Cl:
    - kind: polynomial
      name: Cl_damage_rudder_0
      terms:
      - coefficient: 0.010894160260300484
        powers: {beta: 1}
      validity:
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: Cl_damage_rudder_1
      terms:
      - coefficient: -0.023125892776291145
        powers: {r_hat: 1}
      validity:
        r_hat: [-0.112, 0.112]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: Cl_damage_rudder_2
      terms:
      - coefficient: -0.022102643580237155
        powers: {rudder: 1}
      - coefficient: 0.1635731058957124
        powers: {alpha: 2, rudder: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    Cm:
    - kind: polynomial
      name: Cm_damage_rudder_1
      terms:
      - coefficient: -0.13260023970456658
        powers: {rudder: 2}
      validity:
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    Cn:
    - kind: polynomial
      name: Cn_damage_rudder_0
      terms:
      - coefficient: -0.06201345585413664
        powers: {beta: 1}
      - coefficient: 0.31002476684313596
        powers: {alpha: 2, beta: 1}
      - coefficient: -0.44440278112771947
        powers: {beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
    - kind: polynomial
      name: Cn_damage_rudder_1
      terms:
      - coefficient: 0.12306999567538683
        powers: {r_hat: 1}
      - coefficient: -8.247485628877119
        powers: {r_hat: 3}
      - coefficient: 10.46870496951511
        powers: {alpha: 1, r_hat: 3}
      - coefficient: 0.1269434428011187
        powers: {r_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        r_hat: [-0.112, 0.112]
      scale: 1.0
    - kind: polynomial
      name: Cn_damage_rudder_2
      terms:
      - coefficient: 0.1571578400894276
        powers: {rudder: 1}
      - coefficient: 0.31510557066810607
        powers: {alpha: 2, rudder: 1}
      - coefficient: -0.11891949772907791
        powers: {rudder: 3}
      - coefficient: 0.14299921961215825
        powers: {beta: 1, rudder: 2}
      - coefficient: -0.7709494321500641
        powers: {alpha: 2, beta: 1, rudder: 2}
      - coefficient: -0.2713262889649007
        powers: {beta: 2, rudder: 1}
      - coefficient: 1.5506874731318137
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 5.458326859886345
        powers: {alpha: 5, rudder: 1}
      - coefficient: -2.701327967621396
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.13666051535770696
        powers: {alpha: 1, rudder: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
- name: vertical_tail
  description: 'Vertical Tail Off (DesignSim dC6_damage case 2): bas, ddscale and ddinc increments; surfaces
    lost: rudder; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_vertical_tail_0
      terms:
      - coefficient: -1.2613260287510752
        powers: {beta: 4}
      validity:
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
    - kind: polynomial
      name: CX_damage_vertical_tail_1
      terms:
      - coefficient: 0.0685295578003831
        powers: {rudder: 2}
      - coefficient: -0.1525286683277378
        powers: {alpha: 2, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    CY:
    - kind: polynomial
      name: CY_damage_vertical_tail_0
      terms:
      - coefficient: 0.647681982762446
        powers: {beta: 1}
      - coefficient: -2.139159537956333
        powers: {alpha: 2, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: CY_damage_vertical_tail_1
      terms:
      - coefficient: -0.7134350395571339
        powers: {r_hat: 1}
      - coefficient: 29.349019876488118
        powers: {alpha: 6, r_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: CY_damage_vertical_tail_2
      terms:
      - coefficient: -0.2692682731721652
        powers: {rudder: 1}
      - coefficient: 0.5741047232907046
        powers: {alpha: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    Cl:
    - kind: polynomial
      name: Cl_damage_vertical_tail_0
      terms:
      - coefficient: 0.06401347079025495
        powers: {beta: 1}
      - coefficient: -0.1730204888864433
        powers: {alpha: 2, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: Cl_damage_vertical_tail_1
      terms:
      - coefficient: -0.05024164460609484
        powers: {r_hat: 1}
      validity:
        r_hat: [-0.112, 0.112]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: Cl_damage_vertical_tail_2
      terms:
      - coefficient: -0.022102643580237155
        powers: {rudder: 1}
      - coefficient: 0.1635731058957124
        powers: {alpha: 2, rudder: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    Cm:
    - kind: polynomial
      name: Cm_damage_vertical_tail_0
      terms:
      - coefficient: 0.022501774823964
        powers: {}
      validity: {}
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: Cm_damage_vertical_tail_1
      terms:
      - coefficient: -0.13260023970456658
        powers: {rudder: 2}
      validity:
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
    Cn:
    - kind: polynomial
      name: Cn_damage_vertical_tail_0
      terms:
      - coefficient: -0.3263504428563258
        powers: {beta: 1}
      - coefficient: -395.0163656936879
        powers: {alpha: 5, beta: 1}
      - coefficient: -91.4666136802351
        powers: {alpha: 6, beta: 3}
      - coefficient: -16.771841701568427
        powers: {alpha: 3, beta: 1}
      - coefficient: 158.12090809546882
        powers: {alpha: 4, beta: 1}
      - coefficient: 309.21587078305305
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.3085833362936885
        powers: {beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
    - kind: polynomial
      name: Cn_damage_vertical_tail_1
      terms:
      - coefficient: 0.3154674635358827
        powers: {r_hat: 1}
      - coefficient: -22.936831525241953
        powers: {r_hat: 3}
      - coefficient: 28.34111231344811
        powers: {alpha: 1, r_hat: 3}
      - coefficient: -58.23811013377275
        powers: {alpha: 5, r_hat: 1}
      - coefficient: 0.765080684541992
        powers: {r_hat: 2}
      - coefficient: 271.34155296112675
        powers: {alpha: 4, r_hat: 2}
      - coefficient: 79.83423624273355
        powers: {alpha: 6, r_hat: 1}
      - coefficient: 2.065494110662388
        powers: {alpha: 2, r_hat: 1}
      - coefficient: -334.9171613587117
        powers: {alpha: 6, r_hat: 2}
      - coefficient: -99.69307985942942
        powers: {alpha: 3, r_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      scale: 1.0
    - kind: polynomial
      name: Cn_damage_vertical_tail_2
      terms:
      - coefficient: 0.1571578400894276
        powers: {rudder: 1}
      - coefficient: 0.31510557066810607
        powers: {alpha: 2, rudder: 1}
      - coefficient: -0.11891949772907791
        powers: {rudder: 3}
      - coefficient: 0.14299921961215825
        powers: {beta: 1, rudder: 2}
      - coefficient: -0.7709494321500641
        powers: {alpha: 2, beta: 1, rudder: 2}
      - coefficient: -0.2713262889649007
        powers: {beta: 2, rudder: 1}
      - coefficient: 1.5506874731318137
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 5.458326859886345
        powers: {alpha: 5, rudder: 1}
      - coefficient: -2.701327967621396
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.13666051535770696
        powers: {alpha: 1, rudder: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
- name: left_outboard_flap
  description: 'Left Outboard Flap Off (DesignSim dC6_damage case 3): bas, ddscale and ddinc increments;
    mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_left_outboard_flap_0
      terms:
      - coefficient: -0.0036631483745529947
        powers: {}
      - coefficient: 1.6001844040474185
        powers: {alpha: 4, beta: 1}
      - coefficient: -0.7028396395347196
        powers: {alpha: 3, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    CZ:
    - kind: polynomial
      name: CZ_damage_left_outboard_flap_0
      terms:
      - coefficient: 0.051337226866241294
        powers: {}
      validity: {}
      saturation: {}
      scale: 1.0
    Cl:
    - kind: polynomial
      name: Cl_damage_left_outboard_flap_0
      terms:
      - coefficient: -0.009031230179575274
        powers: {}
      - coefficient: 0.007790734461635922
        powers: {beta: 1}
      - coefficient: -0.043986665290633165
        powers: {alpha: 1}
      - coefficient: 0.09600917771318272
        powers: {alpha: 2}
      - coefficient: -0.060615856529975295
        powers: {alpha: 1, beta: 1}
      - coefficient: 25.596341609358724
        powers: {alpha: 6, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
    - kind: polynomial
      name: Cl_damage_left_outboard_flap_1
      terms:
      - coefficient: 0.016815164961873214
        powers: {p_hat: 1}
      validity:
        p_hat: [-0.107, 0.107]
      saturation: {}
      scale: 1.0
    Cm:
    - kind: polynomial
      name: Cm_damage_left_outboard_flap_0
      terms:
      - coefficient: 0.02662223016342401
        powers: {}
      - coefficient: 0.08402350068450387
        powers: {beta: 1}
      validity:
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation: {}
      scale: 1.0
    Cn:
    - kind: polynomial
      name: Cn_damage_left_outboard_flap_0
      terms:
      - coefficient: -0.0019749013119908935
        powers: {}
      - coefficient: 0.013530610660465786
        powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
- name: left_wingtip
  description: 'Left Wingtip(25%) Off (DesignSim dC6_damage case 4): bas, ddscale and ddinc increments;
    surfaces lost: left aileron; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_left_wingtip_0
      terms:
      - coefficient: -0.0011889745774633304
        powers: {}
      - coefficient: 3.9971588708902055
        powers: {alpha: 3}
      - coefficient: -0.052875951410702296
        powers: {alpha: 1}
      - coefficient: -10.85590934761399
        powers: {alpha: 4}
      - coefficient: 8.921901178088307
        powers: {alpha: 5}
      - coefficient: -0.29838318302993005
        powers: {alpha: 2}
      - coefficient: -0.032915712131189497
        powers: {beta: 2}
      - coefficient: -0.15888675193533564
        powers: {alpha: 4, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
    - kind: polynomial
      name: CX_damage_left_wingtip_1
      terms:
      - coefficient: -0.31280356525655306
        powers: {alpha: 1, aileron: 2, beta: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
    CZ:
    - kind: polynomial
      name: CZ_damage_left_wingtip_0
      terms:
      - coefficient: 0.3470879139807107
        powers: {alpha: 1}
      - coefficient: -0.4861420470544567
        powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    Cl:
    - kind: polynomial
      name: Cl_damage_left_wingtip_0
      terms:
      - coefficient: -0.1919876772365673
        powers: {alpha: 1}
      - coefficient: -0.07632469874539967
        powers: {alpha: 2}
      - coefficient: 11.738602917753763
        powers: {alpha: 5}
      - coefficient: 0.0007301769262781573
        powers: {}
      - coefficient: 0.027360962889106503
        powers: {alpha: 1, beta: 1}
      - coefficient: 4.800035433167311
        powers: {alpha: 3}
      - coefficient: 0.008901450086280877
        powers: {beta: 1}
      - coefficient: -0.13952257036877255
        powers: {alpha: 2, beta: 1}
      - coefficient: -14.008969945323368
        powers: {alpha: 4}
      - coefficient: 15.146383017617113
        powers: {alpha: 6, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
    - kind: polynomial
      name: Cl_damage_left_wingtip_1
      terms:
      - coefficient: 0.10331959563739697
        powers: {p_hat: 1}
      - coefficient: 279.6685772939976
        powers: {alpha: 6, p_hat: 1}
      - coefficient: -345.7214873589781
        powers: {alpha: 5, p_hat: 1}
      - coefficient: -4.662019599183627
        powers: {alpha: 2, p_hat: 1}
      - coefficient: 120.57505090696593
        powers: {alpha: 4, p_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: Cl_damage_left_wingtip_2
      terms:
      - coefficient: 0.03526839496675552
        powers: {aileron: 1}
      - coefficient: -0.3066905885020249
        powers: {alpha: 2, aileron: 1}
      - coefficient: 0.5151290934904111
        powers: {alpha: 3, aileron: 1}
      - coefficient: -0.08113818580625426
        powers: {alpha: 1, aileron: 2}
      - coefficient: 0.023296307629237758
        powers: {aileron: 2}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    Cm:
    - kind: polynomial
      name: Cm_damage_left_wingtip_0
      terms:
      - coefficient: 0.2839300421690256
        powers: {alpha: 1}
      - coefficient: -0.42296019537403773
        powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: Cm_damage_left_wingtip_1
      terms:
      - coefficient: -0.06612543297788409
        powers: {aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
      saturation: {}
      scale: 1.0
    Cn:
    - kind: polynomial
      name: Cn_damage_left_wingtip_0
      terms:
      - coefficient: 0.052745858650670434
        powers: {alpha: 2, beta: 1}
      - coefficient: 0.03114998936414032
        powers: {alpha: 5}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
- name: left_elevator
  description: 'Left Elevator Off (DesignSim dC6_damage case 5): bas, ddscale and ddinc increments; surfaces
    lost: left elevator segments; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_left_elevator_0
      terms:
      - coefficient: -0.0012403719808674256
        powers: {}
      - coefficient: 110.70818606929988
        powers: {alpha: 2, beta: 4}
      - coefficient: 3.473351675376691
        powers: {alpha: 1, beta: 2}
      - coefficient: 29.494053683619153
        powers: {alpha: 4}
      - coefficient: -0.9058148300629472
        powers: {alpha: 2}
      - coefficient: 77.11741492100982
        powers: {alpha: 6}
      - coefficient: -90.42487659140635
        powers: {alpha: 5}
      - coefficient: 55.56405386800954
        powers: {alpha: 5, beta: 2}
      - coefficient: -50.010442832576395
        powers: {alpha: 1, beta: 4}
      - coefficient: -29.01535568380728
        powers: {alpha: 3, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
    - kind: polynomial
      name: CX_damage_left_elevator_2
      terms:
      - coefficient: 0.029629385573182152
        powers: {elevator: 2}
      - coefficient: 1.0614242647249261
        powers: {alpha: 2, elevator: 3}
      - coefficient: 1.3656576822405597
        powers: {alpha: 2, elevator: 4}
      - coefficient: -0.04604497460000886
        powers: {alpha: 1, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      scale: 1.0
    CZ:
    - kind: polynomial
      name: CZ_damage_left_elevator_2
      terms:
      - coefficient: 0.17699797379331503
        powers: {elevator: 1}
      validity:
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation: {}
      scale: 1.0
    Cl:
    - kind: polynomial
      name: Cl_damage_left_elevator_0
      terms:
      - coefficient: -0.021418821583362915
        powers: {alpha: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    Cm:
    - kind: polynomial
      name: Cm_damage_left_elevator_0
      terms:
      - coefficient: 4.349141504933681
        powers: {alpha: 3}
      - coefficient: -0.03511495761875846
        powers: {}
      - coefficient: -6.39682269558437
        powers: {alpha: 4}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: Cm_damage_left_elevator_1
      terms:
      - coefficient: 7.005908530114779
        powers: {q_hat: 1}
      validity:
        q_hat: [-0.0075, 0.0075]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: Cm_damage_left_elevator_2
      terms:
      - coefficient: 0.9443296550915323
        powers: {elevator: 1}
      - coefficient: -0.7532691593524379
        powers: {elevator: 3}
      - coefficient: -0.6423640985648725
        powers: {alpha: 1, elevator: 2}
      - coefficient: 0.7052338397851615
        powers: {elevator: 4}
      - coefficient: -1.4404828682253492
        powers: {alpha: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      scale: 1.0
    Cn:
    - kind: polynomial
      name: Cn_damage_left_elevator_0
      terms:
      - coefficient: -0.0015191050419501224
        powers: {}
      validity: {}
      saturation: {}
      scale: 1.0
- name: left_stabilizer
  description: 'Left Stabilizer Off (DesignSim dC6_damage case 6): bas, ddscale and ddinc increments;
    surfaces lost: left elevator segments; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_left_stabilizer_0
      terms:
      - coefficient: -0.003595628429921425
        powers: {}
      - coefficient: -0.02877924424494805
        powers: {alpha: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: CX_damage_left_stabilizer_1
      terms:
      - coefficient: -66.22511324616872
        powers: {alpha: 2, q_hat: 1}
      - coefficient: -2484.676088266225
        powers: {alpha: 2, q_hat: 2}
      - coefficient: 4015.143443334841
        powers: {alpha: 6, q_hat: 1}
      - coefficient: -5021.452715781702
        powers: {alpha: 5, q_hat: 1}
      - coefficient: 1771.6748839357153
        powers: {alpha: 4, q_hat: 1}
      - coefficient: 4777.7212914303755
        powers: {alpha: 3, q_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
    - kind: polynomial
      name: CX_damage_left_stabilizer_2
      terms:
      - coefficient: 0.029629385573182152
        powers: {elevator: 2}
      - coefficient: 1.0614242647249261
        powers: {alpha: 2, elevator: 3}
      - coefficient: 1.3656576822405597
        powers: {alpha: 2, elevator: 4}
      - coefficient: -0.04604497460000886
        powers: {alpha: 1, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      scale: 1.0
    CZ:
    - kind: polynomial
      name: CZ_damage_left_stabilizer_0
      terms:
      - coefficient: 0.13114329743856876
        powers: {alpha: 2}
      - coefficient: -0.034599587693129374
        powers: {}
      - coefficient: 0.2566671050203554
        powers: {alpha: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
    - kind: polynomial
      name: CZ_damage_left_stabilizer_1
      terms:
      - coefficient: 6.056186876673446
        powers: {q_hat: 1}
      validity:
        q_hat: [-0.0075, 0.0075]
      saturation: {}
      scale: 1.0
    - kind: polynomial
      name: CZ_damage_left_stabilizer_2
      terms:
      - coefficient: 0.17699797379331503
        powers: {elevator: 1}
      validity:
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation: {}
      scale: 1.0
    Cl:
    - kind: polynomial
      name: Cl_damage_left_stabilizer_0
      terms:
      - coefficient: -0.01483294383701553
        powers: {alpha: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation: {}
      scale: 1.0
    Cm:
    - kind: polynomial
      name: Cm_damage_left_stabilizer_0
      terms:
      - coefficient: 13.60701037034876
        powers: {alpha: 6, beta: 1}
      - coefficient: -0.16114127175271947
        powers: {}
      - coefficient: 1.0523268258641088
        powers: {alpha: 1}
      - coefficient: -26.101566736639633
        powers: {alpha: 5}
      - coefficient: 2.4930793476929938
        powers: {beta: 3}
      - coefficient: -1.4177787390448113
        powers: {alpha: 1, beta: 1}
      - coefficient: 0.28014406659282803
        powers: {beta: 1}
      - coefficient: 14.616420672428083
        powers: {alpha: 4}
      - coefficient: 0.9774389789393817
        powers: {beta: 2}
      - coefficient: -7.093575879424496
        powers: {alpha: 2, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
    - kind: polynomial
      name: Cm_damage_left_stabilizer_1
      terms:
      - coefficient: 24.183357257089792
        powers: {q_hat: 1}
      - coefficient: 196.28750451792106
        powers: {q_hat: 2}
      - coefficient: -10.495867896482354
        powers: {alpha: 1, q_hat: 1}
      - coefficient: 70587.22073236744
        powers: {alpha: 4, q_hat: 2}
      - coefficient: -18184.440475553864
        powers: {alpha: 2, q_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
    - kind: polynomial
      name: Cm_damage_left_stabilizer_2
      terms:
      - coefficient: 0.9443296550915323
        powers: {elevator: 1}
      - coefficient: -0.7532691593524379
        powers: {elevator: 3}
      - coefficient: -0.6423640985648725
        powers: {alpha: 1, elevator: 2}
      - coefficient: 0.7052338397851615
        powers: {elevator: 4}
      - coefficient: -1.4404828682253492
        powers: {alpha: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      scale: 1.0
    Cn:
    - kind: polynomial
      name: Cn_damage_left_stabilizer_0
      terms:
      - coefficient: -0.011998355874500226
        powers: {alpha: 1}
      - coefficient: 0.0009635647650298174
        powers: {}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation: {}
      scale: 1.0
