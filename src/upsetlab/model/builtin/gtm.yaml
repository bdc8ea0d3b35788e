# NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF, alpha -5..85 deg, beta +-45 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py gtm   (about 7 s)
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
#   1, CX.q_hat 1, CZ.q_hat 1, Cm.q_hat 1, CX.elevator 2, CZ.elevator 1, Cm.elevator 1.2,
#   CX.aileron 3, CX.rudder 3, CY.aileron 4, CY.rudder 4, CZ.aileron 3, CZ.rudder 3, Cl.aileron
#   3.5, Cl.rudder 3.5, Cm.aileron 3, Cm.rudder 3, Cn.aileron 3.5, Cn.rudder 3.5; piece caps:
#   Cn.aileron 12, Cn.rudder 12, Cl.aileron 12, CY.rudder 12
# Validity box (rad; rates non-dimensional): alpha [-0.08727, 1.484], beta [-0.7854, 0.7854], p_hat [-0.107, 0.107], q_hat [-0.0075, 0.0075], r_hat [-0.112, 0.112], elevator [-0.5236, 0.3491], aileron [-0.3491, 0.3491], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 6.44 %, 995 terms, cond 89216  (static:b158, elevator-30:b118, elevator-20:b115, elevator-10:b59, elevator+10:b32, elevator+20:b46, aileron+-10:b116, aileron+-20:b114, rudder+-10:b70, rudder+-30:b77, q_hat:b90)
#   CY: 4.43 %, 426 terms, cond 159441  (static:b42, aileron+-10:b106, aileron+-20:b106, rudder+-10:b82, rudder+-30:p37, p_hat:b39, r_hat:p14)
#   CZ: 1.79 %, 535 terms, cond 6824  (static:b111, elevator-30:b74, elevator-20:p19, elevator-10:b40, elevator+10:p10, elevator+20:p9, aileron+-10:b63, aileron+-20:b69, rudder+-10:b61, rudder+-30:b40, q_hat:b39)
#   Cl: 5.35 %, 550 terms, cond 85065  (static:b79, aileron+-10:b122, aileron+-20:b186, rudder+-10:p22, rudder+-30:p26, p_hat:b65, r_hat:b50)
#   Cm: 3.81 %, 849 terms, cond 155118  (static:b153, elevator-30:b124, elevator-20:b128, elevator-10:p30, elevator+10:p30, elevator+20:b114, aileron+-10:p49, aileron+-20:b129, rudder+-10:p25, rudder+-30:p27, q_hat:b40)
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
# Trims vs the tables (38 of 40 cases trimmed on both, level/climb/turn 52-120 ft/s): max |d alpha| 1.29 deg, thrust 5.5 %,
#   elevator 5.39 deg; eigenvalue error |dl|/(|l|+0.05) median 6.4 %, 90th percentile 20.9 %.
# Level branch in V from 100 ft/s (tables / model): thrust limit 73.08 / 72.98 ft/s; end 50.94 / 52.54 ft/s
# Total 4084 terms. Mass, geometry, effectors and engines as in the reference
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
      - - coefficient: 0.1531011416354416
          powers: {elevator: 1}
        - coefficient: 0.46162370719291257
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.8674856170203036
          powers: {beta: 2, elevator: 1}
        - coefficient: -22.630387021168833
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -70.00582117701394
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 9.960932958549455
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.044275091441351604
          powers: {beta: 1, elevator: 1}
      - - coefficient: -1.2935910815713456
          powers: {elevator: 1}
        - coefficient: -0.0545007245715235
          powers: {beta: 5, elevator: 1}
        - coefficient: 1.021661099003213
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -17.073377999487445
          powers: {alpha: 1, elevator: 1}
        - coefficient: -106.6146149177552
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.04567494746119554
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.7364882425054369
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -13.24489146892298
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -0.6951189248886795
          powers: {beta: 6, elevator: 1}
        - coefficient: -4.670083856198919
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 21.424740918944575
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 1.3427372848586514
          powers: {beta: 2, elevator: 1}
        - coefficient: -12.387772268788387
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 11.197739642054717
          powers: {elevator: 1}
        - coefficient: -20.416134165187373
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.957910496152706
          powers: {beta: 6, elevator: 1}
        - coefficient: -31.977011703414934
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -218.27257244018446
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1346.738328854865
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.1364036091505471
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.11137132536132029
          powers: {beta: 1, elevator: 1}
        - coefficient: 2.9423616305513645
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.7804219450290307
          powers: {beta: 5, elevator: 1}
        - coefficient: 5.790435512135038
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -18.11811977828629
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -1.7471195590062236
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -7.791012692909263
          powers: {elevator: 1}
        - coefficient: 0.5693257219557036
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.0106825990630837
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -28.353263207849764
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.864336071441972
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.6783169781925643
          powers: {beta: 1, elevator: 1}
        - coefficient: 7.152635431783054
          powers: {alpha: 2, elevator: 1}
        - coefficient: 326.3542230049933
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2.5912353043033955
          powers: {beta: 3, elevator: 1}
        - coefficient: 12.947500883631886
          powers: {alpha: 1, beta: 3, elevator: 1}
      - - coefficient: -9.979815016720183
          powers: {elevator: 1}
        - coefficient: -0.5000681423288436
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.923410931091491
          powers: {beta: 6, elevator: 1}
        - coefficient: 10.398078391368676
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.48122948682938527
          powers: {alpha: 1, elevator: 1}
        - coefficient: 28.39790426335018
          powers: {alpha: 2, elevator: 1}
        - coefficient: 22.92396601602193
          powers: {alpha: 3, elevator: 1}
        - coefficient: 5.261910175955653
          powers: {beta: 1, elevator: 1}
        - coefficient: -20.507884316964468
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 20.40845039958673
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -16.044612261306924
          powers: {beta: 3, elevator: 1}
        - coefficient: 58.409342634746984
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -54.67620666832416
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.4157402745279008
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.2721556128712503
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.406643153105703
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -13.735131646690231
          powers: {elevator: 1}
        - coefficient: 15.314383562427922
          powers: {alpha: 1, elevator: 1}
        - coefficient: 45.582468131266985
          powers: {alpha: 2, elevator: 1}
        - coefficient: -59.39207313632904
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2.168171433080002
          powers: {beta: 6, elevator: 1}
        - coefficient: 3.53804393027498
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.017717766373691674
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.04148506680886833
          powers: {beta: 3, elevator: 1}
        - coefficient: -1.0503173373690589
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.25877735931571094
          powers: {beta: 2, elevator: 1}
      - - coefficient: 1.959493801029488
          powers: {elevator: 1}
        - coefficient: -0.7017229813332984
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.2079770476325344
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -9.861608134327279
          powers: {beta: 4, elevator: 1}
        - coefficient: 28.585945039187674
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2.62806564654076
          powers: {alpha: 1, elevator: 1}
        - coefficient: -13.968464215470682
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.04635440310750583
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.10020846495592071
          powers: {beta: 3, elevator: 1}
        - coefficient: 9.854877785677212
          powers: {alpha: 3, elevator: 1}
        - coefficient: -25.711628917435302
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 3.19814539778547
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 31.09524165223302
          powers: {beta: 2, elevator: 1}
        - coefficient: -109.60354320630385
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.11735318555035223
          powers: {elevator: 1}
        - coefficient: 26.902918093910316
          powers: {beta: 4, elevator: 1}
        - coefficient: -53.463383882064704
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.20913537818972508
          powers: {alpha: 1, elevator: 1}
        - coefficient: 128.58448496682058
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -49.5665157564781
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.0650444085199236
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.06037359964991969
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.13514825145322445
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.1228306362139572
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 20.904103915400274
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 3.189484257695955
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 0.24239853870242448
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.20459131458085814
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -1.9334242049432961
          powers: {elevator: 1}
        - coefficient: 9.933577983855573
          powers: {alpha: 1, elevator: 1}
        - coefficient: -12.919555156128782
          powers: {alpha: 2, elevator: 1}
        - coefficient: 3.861928598522972
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.6633404869791115
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 5.049015789954444
          powers: {alpha: 3, elevator: 1}
        - coefficient: -5.716393294590747
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.24172472497561
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.047017138836602426
          powers: {beta: 5, elevator: 1}
      - - coefficient: 15.216672937419073
          powers: {elevator: 1}
        - coefficient: 0.40275199795963823
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.3946762156262961
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -32.734343531201695
          powers: {alpha: 1, elevator: 1}
        - coefficient: 22.76288364905608
          powers: {alpha: 2, elevator: 1}
        - coefficient: -4.958352335703076
          powers: {alpha: 3, elevator: 1}
        - coefficient: -121.93084506049487
          powers: {beta: 2, elevator: 1}
        - coefficient: 245.8216019139909
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.5404593161005384
          powers: {beta: 4, elevator: 1}
        - coefficient: -165.41920981345316
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 37.1732713769226
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.029833839562072532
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
      - - coefficient: -2.573665843441656
          powers: {elevator: 1}
        - coefficient: -19.774804598884028
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.5205809569668132
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.482910769523384
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 121.13507117446895
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 28.060853233739852
          powers: {beta: 6, elevator: 1}
        - coefficient: 141.45018905731123
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -44.38012449323269
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.0018226154313599587
          powers: {beta: 1, elevator: 1}
      - - coefficient: 3.5785154110501725
          powers: {elevator: 1}
        - coefficient: 2.9410246741911346
          powers: {beta: 2, elevator: 1}
        - coefficient: 27.67003193081918
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -4.868166658956221
          powers: {alpha: 1, elevator: 1}
        - coefficient: 283.3457919631518
          powers: {alpha: 2, elevator: 1}
        - coefficient: -9.172682932512396
          powers: {beta: 4, elevator: 1}
        - coefficient: -30.794413890487423
          powers: {beta: 6, elevator: 1}
        - coefficient: 279.7959573550754
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -3141.328443859192
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -163.26135760876056
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.027804598745261012
          powers: {beta: 1, elevator: 1}
      - - coefficient: -12.628075353699412
          powers: {elevator: 1}
        - coefficient: 16.388037446890614
          powers: {alpha: 1, elevator: 1}
        - coefficient: 79.14377494858584
          powers: {beta: 4, elevator: 1}
        - coefficient: -578.8521335038192
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 249.66871444148285
          powers: {alpha: 2, elevator: 1}
        - coefficient: -950.6564877990501
          powers: {alpha: 3, elevator: 1}
        - coefficient: -23.274838239346778
          powers: {beta: 2, elevator: 1}
        - coefficient: 181.9872908975085
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -476.93115190469973
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 61.91062911084775
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.0020581634811969183
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.08783164146722162
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: 0.8873220763322879
          powers: {elevator: 1}
        - coefficient: 23.24289333001376
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.734146280022259
          powers: {alpha: 2, elevator: 1}
        - coefficient: -149.8318956021352
          powers: {beta: 6, elevator: 1}
        - coefficient: 593.9460171973482
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -508.5817905347238
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 171.66148108942892
          powers: {beta: 4, elevator: 1}
        - coefficient: -162.4521829948265
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 6.525291433349477
          powers: {beta: 2, elevator: 1}
        - coefficient: -165.34756274669357
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1868.9960457366299
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 3449.9064946996814
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 4.8615144239635075
          powers: {elevator: 1}
        - coefficient: -4.555415175068591
          powers: {beta: 4, elevator: 1}
        - coefficient: -25.488531603191543
          powers: {beta: 6, elevator: 1}
        - coefficient: 47.05384704104067
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -3.4691544623285493
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.9997180928904115
          powers: {alpha: 2, elevator: 1}
        - coefficient: -23.042321309393028
          powers: {alpha: 3, elevator: 1}
        - coefficient: -14.795972669561134
          powers: {beta: 2, elevator: 1}
        - coefficient: 52.14209845789181
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -47.32890687944421
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.31948307783567215
          powers: {beta: 1, elevator: 1}
        - coefficient: 1.4262938927002702
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -1.585302188150259
          powers: {alpha: 2, beta: 1, elevator: 1}
      - - coefficient: 8.70463540323824
          powers: {elevator: 1}
        - coefficient: 2.63775543988732
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.3301806320656016
          powers: {beta: 6, elevator: 1}
        - coefficient: -7.665607008282761
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -8.862953258411633
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.2560381883144702
          powers: {beta: 2, elevator: 1}
        - coefficient: -34.29938984945672
          powers: {alpha: 2, elevator: 1}
        - coefficient: 44.117199287275106
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.01459929605748901
          powers: {beta: 1, elevator: 1}
      - - coefficient: 17.320261067142233
          powers: {beta: 6, elevator: 1}
        - coefficient: 2.702657602600377
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -104.21524479803927
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 94.12995366906064
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -2.644237798365699
          powers: {elevator: 1}
        - coefficient: 0.13917080872217188
          powers: {beta: 3, elevator: 1}
        - coefficient: -1.0691080523319003
          powers: {alpha: 1, elevator: 1}
        - coefficient: 13.611817254782286
          powers: {alpha: 2, elevator: 1}
        - coefficient: -10.593003280110457
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.8210077051529139
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.1903380417330056
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.272378920173279
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 6.922945526478729
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.05911874749638917
          powers: {beta: 1, elevator: 1}
      - - coefficient: 0.02248164818935139
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.027691882480874425
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 1.016424188732492
          powers: {elevator: 1}
        - coefficient: -0.5272331219381395
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.3385139287467025
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.7492798165049268
          powers: {alpha: 3, elevator: 1}
        - coefficient: -3.22854599766928
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.5798468930628462
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.8470018029301607
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 8.981490175077958
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -28.66781336117442
          powers: {beta: 6, elevator: 1}
        - coefficient: -21.32388210453487
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 131.5894070803705
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -82.1621654252696
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -32.488071169762364
          powers: {beta: 4, elevator: 1}
        - coefficient: 71.41928906453373
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -32.74628369892632
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 4.252556750243473
          powers: {elevator: 1}
        - coefficient: -22.12968775750608
          powers: {alpha: 1, elevator: 1}
        - coefficient: 28.92322411658525
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.07828431727685786
          powers: {beta: 5, elevator: 1}
        - coefficient: -11.31225647965239
          powers: {alpha: 3, elevator: 1}
        - coefficient: 49.49753105765603
          powers: {beta: 2, elevator: 1}
        - coefficient: -90.09549057054623
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 39.932983619664576
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -15.301318628497205
          powers: {elevator: 1}
        - coefficient: 34.544442788661314
          powers: {alpha: 1, elevator: 1}
        - coefficient: -23.970894803819863
          powers: {alpha: 2, elevator: 1}
        - coefficient: 4.761213393980888
          powers: {alpha: 3, elevator: 1}
        - coefficient: 13.407635206331896
          powers: {beta: 4, elevator: 1}
        - coefficient: -6.047859609715306
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -5.7590822769695045
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.2891478173595345
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.4624386186062878
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.0835622968910802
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
      - - coefficient: -0.19423152049111606
          powers: {elevator: 1}
        - coefficient: -0.5459080365920805
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.03399577239730665
          powers: {elevator: 1}
        - coefficient: -1.563242192020452
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.3071716714578149
          powers: {beta: 2, elevator: 1}
        - coefficient: -5.791689812516765
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 0.2712525561353667
          powers: {elevator: 1}
        - coefficient: 0.21335851106192402
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.561739278944858
          powers: {beta: 4, elevator: 1}
        - coefficient: -8.38801843290256
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2.0674366101303376
          powers: {beta: 2, elevator: 1}
        - coefficient: -23.258113737407285
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 30.600692095585945
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.7913406490952846
          powers: {elevator: 1}
        - coefficient: 5.9967683462787535
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.40390084017856
          powers: {alpha: 1, elevator: 1}
        - coefficient: -18.744492445738366
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 0.013613401721499097
          powers: {elevator: 1}
        - coefficient: 0.1761450324346941
          powers: {beta: 2, elevator: 1}
        - coefficient: 5.180481231218638
          powers: {beta: 4, elevator: 1}
        - coefficient: -13.045479039549788
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.07877712766067844
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.11065225674616487
          powers: {elevator: 1}
        - coefficient: 0.1676806498263905
          powers: {beta: 4, elevator: 1}
        - coefficient: 4.701043333036541
          powers: {beta: 6, elevator: 1}
        - coefficient: -8.81044071279453
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.627776570316749
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.0353491031908103
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.10693082437967437
          powers: {elevator: 1}
        - coefficient: -2.117149033625544
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.152930907350252
          powers: {beta: 6, elevator: 1}
        - coefficient: -3.468363348816491
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -3.22608995374727
          powers: {elevator: 1}
        - coefficient: 9.723331159131327
          powers: {alpha: 1, elevator: 1}
        - coefficient: -9.515669663530668
          powers: {alpha: 2, elevator: 1}
        - coefficient: 3.124860411917137
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.8480969857515608
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.4627060474156446
          powers: {beta: 6, elevator: 1}
        - coefficient: -4.607922979036313
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 35.20785546003483
          powers: {beta: 6, elevator: 1}
        - coefficient: -61.173194513745266
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 26.874651952488964
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -3.9467369370770586
          powers: {elevator: 1}
        - coefficient: 14.138223719705856
          powers: {alpha: 1, elevator: 1}
        - coefficient: -15.777979023011136
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.354493055273255
          powers: {beta: 4, elevator: 1}
        - coefficient: -14.643163661536672
          powers: {beta: 2, elevator: 1}
        - coefficient: 27.12311433642328
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 5.719371190191482
          powers: {alpha: 3, elevator: 1}
        - coefficient: -12.349997167784235
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -7.295809028592279
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.558912121835764
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 3.3447876610232994
          powers: {elevator: 1}
        - coefficient: -6.809930862996741
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.4611624577086832
          powers: {alpha: 2, elevator: 1}
        - coefficient: 3.3112472265430517
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.9167899610335764
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.3140868066050038
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.6707287903918714
          powers: {alpha: 1, beta: 5, elevator: 1}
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
      - - coefficient: 0.06978782189279106
          powers: {elevator: 1}
        - coefficient: -0.1263304105707891
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.029834786243270704
          powers: {elevator: 1}
        - coefficient: -0.3709806287141177
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.20785237601226203
          powers: {elevator: 1}
        - coefficient: -0.7567006933920442
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.04897388524679969
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.061167548984153046
          powers: {elevator: 1}
        - coefficient: -3.2009741736688997
          powers: {beta: 6, elevator: 1}
        - coefficient: 12.661428524682233
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.07291255922421841
          powers: {elevator: 1}
        - coefficient: -2.453539813235938
          powers: {beta: 4, elevator: 1}
        - coefficient: 4.629464758701228
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.4185776107430721
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.04434632943843089
          powers: {elevator: 1}
        - coefficient: 0.8578413202745678
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.04782269201512085
          powers: {elevator: 1}
        - coefficient: 0.5112325955405085
          powers: {beta: 4, elevator: 1}
      - - coefficient: 0.5224198786192755
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.03910838831732156
          powers: {elevator: 1}
        - coefficient: -0.02423388888050365
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.688785095574341
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.9439186942157176
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 1.2224846700521435
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.0753210572940635
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.23603119052620686
          powers: {elevator: 1}
        - coefficient: -0.18989779609696922
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.1570646468405956
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.648299539576819
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.1892976027238413
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.11401329072369769
          powers: {elevator: 1}
        - coefficient: 0.05196665290037235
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
    - kind: blended
      name: CX_elevator+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.06632649492696534
          powers: {elevator: 1}
        - coefficient: 0.19312003985041687
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.03501360820701181
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.3987828737527444
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: 0.11286776615859521
          powers: {elevator: 1}
        - coefficient: 1.1976916939026818
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.054762139062417586
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.9090553214820819
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -1.8812546955506912
          powers: {elevator: 1}
        - coefficient: 13.042293144970555
          powers: {alpha: 1, elevator: 1}
        - coefficient: -73.7368348340663
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.01937614632898216
          powers: {beta: 2, elevator: 1}
      - - coefficient: 7.6357453249657725
          powers: {elevator: 1}
        - coefficient: -20.259360750118045
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.022661881963761708
          powers: {beta: 4, elevator: 1}
      - - coefficient: 1.9897262397687028
          powers: {elevator: 1}
        - coefficient: -0.2827923009055651
          powers: {beta: 6, elevator: 1}
        - coefficient: 3.7395125255882316
          powers: {alpha: 1, elevator: 1}
        - coefficient: -31.268200981955868
          powers: {alpha: 2, elevator: 1}
        - coefficient: 33.715524206629624
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.09647853565217096
          powers: {elevator: 1}
        - coefficient: -0.5293581420724818
          powers: {beta: 6, elevator: 1}
      - - coefficient: -0.06647059596978144
          powers: {elevator: 1}
        - coefficient: -0.6283867720665969
          powers: {beta: 6, elevator: 1}
      - - coefficient: -0.056021694157838545
          powers: {elevator: 1}
        - coefficient: 0.5347442731315788
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.5363463445118553
          powers: {beta: 6, elevator: 1}
        - coefficient: 1.6239969925936262
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1.772476217005337
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.9123377254456824
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -1.2230456483393957
          powers: {elevator: 1}
        - coefficient: 0.6969041893696081
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.5535300320149945
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.6090905469847725
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1.9629782348939553
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.8382615330644761
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.3521042400554611
          powers: {beta: 6, elevator: 1}
      - - coefficient: 8.573247067816194
          powers: {elevator: 1}
        - coefficient: -15.06300635449933
          powers: {alpha: 1, elevator: 1}
        - coefficient: 8.374491142219126
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.4422715519357958
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.03634356933960154
          powers: {beta: 3, elevator: 1}
        - coefficient: -107.79502891788637
          powers: {beta: 6, elevator: 1}
        - coefficient: 183.23993503093726
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -96.36490529253048
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 14.664544821025228
          powers: {alpha: 3, beta: 6, elevator: 1}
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
      - - coefficient: -0.26493907263118693
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.3162258716327905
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
      - - coefficient: 1.6385931756900511
          powers: {aileron: 1}
        - coefficient: 13.883179623730229
          powers: {alpha: 1, aileron: 1}
        - coefficient: 32.18329341672547
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.5107608101559865
          powers: {beta: 4, aileron: 1}
      - - coefficient: 3.598010147858509
          powers: {aileron: 1}
        - coefficient: -0.016922060994842534
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.8794636940432574
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -32.159631433120005
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 50.29181375707681
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -40.02234599403035
          powers: {aileron: 1}
        - coefficient: 370.4650606993143
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1293.4847718257195
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1863.3190667361152
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.04948312126775633
          powers: {beta: 2, aileron: 1}
      - - coefficient: -3.0382001062714785
          powers: {aileron: 1}
        - coefficient: -0.18430841123352348
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.5368156589137414
          powers: {aileron: 1}
      - - coefficient: -10.053332360096556
          powers: {aileron: 1}
        - coefficient: 35.92947837911162
          powers: {alpha: 1, aileron: 1}
        - coefficient: -33.111014069619195
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 16.92681695924021
          powers: {aileron: 1}
        - coefficient: -43.573613814851775
          powers: {alpha: 1, aileron: 1}
        - coefficient: 28.538117494819918
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -29.473048552091786
          powers: {beta: 4, aileron: 1}
        - coefficient: -116.30642388431555
          powers: {beta: 2, aileron: 1}
        - coefficient: 388.11808995573847
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -434.7406814639705
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 162.81831642991443
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -10.482909259001017
          powers: {aileron: 1}
        - coefficient: 13.24016091449869
          powers: {alpha: 1, aileron: 1}
        - coefficient: 81.26314635100272
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -64.99491257978242
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 13.221269660626236
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 6.5760754426023755
          powers: {alpha: 2, aileron: 1}
        - coefficient: -9.48018104023012
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 398.7006800455136
          powers: {beta: 2, aileron: 1}
        - coefficient: -1033.140798233727
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 869.3886093426563
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -236.14025219819575
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 20.7384563820196
          powers: {aileron: 1}
        - coefficient: -34.86919368777376
          powers: {alpha: 1, aileron: 1}
        - coefficient: 14.659252582058583
          powers: {alpha: 2, aileron: 1}
        - coefficient: -635.5213300905833
          powers: {beta: 4, aileron: 1}
        - coefficient: 1670.6989603852735
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1433.3588111764002
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 399.87511540897293
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 65.69776946293075
          powers: {aileron: 1}
        - coefficient: -139.38294671103674
          powers: {alpha: 1, aileron: 1}
        - coefficient: 96.90255897220104
          powers: {alpha: 2, aileron: 1}
        - coefficient: -280.88401498627206
          powers: {beta: 2, aileron: 1}
        - coefficient: 418.47422265382426
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1504.0664222116563
          powers: {beta: 6, aileron: 1}
        - coefficient: -2855.0370405272165
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 1745.2847124642622
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -337.63155013240805
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -154.87521364300312
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -21.92788925118579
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
      - - coefficient: -1.6385931756900511
          powers: {aileron: 1}
        - coefficient: -13.883179623730229
          powers: {alpha: 1, aileron: 1}
        - coefficient: -32.18329341672547
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.5107608101559865
          powers: {beta: 4, aileron: 1}
      - - coefficient: -3.598010147858509
          powers: {aileron: 1}
        - coefficient: 0.016922060994842534
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.8794636940432574
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 32.159631433120005
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -50.29181375707681
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 40.02234599403035
          powers: {aileron: 1}
        - coefficient: -370.4650606993143
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1293.4847718257195
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1863.3190667361152
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.04948312126775633
          powers: {beta: 2, aileron: 1}
      - - coefficient: 3.0382001062714785
          powers: {aileron: 1}
        - coefficient: 0.18430841123352348
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.5368156589137414
          powers: {aileron: 1}
      - - coefficient: 10.053332360096556
          powers: {aileron: 1}
        - coefficient: -35.92947837911162
          powers: {alpha: 1, aileron: 1}
        - coefficient: 33.111014069619195
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -16.92681695924021
          powers: {aileron: 1}
        - coefficient: 43.573613814851775
          powers: {alpha: 1, aileron: 1}
        - coefficient: -28.538117494819918
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 29.473048552091786
          powers: {beta: 4, aileron: 1}
        - coefficient: 116.30642388431555
          powers: {beta: 2, aileron: 1}
        - coefficient: -388.11808995573847
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 434.7406814639705
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -162.81831642991443
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 10.482909259001017
          powers: {aileron: 1}
        - coefficient: -13.24016091449869
          powers: {alpha: 1, aileron: 1}
        - coefficient: -81.26314635100272
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 64.99491257978242
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -13.221269660626236
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -6.5760754426023755
          powers: {alpha: 2, aileron: 1}
        - coefficient: 9.48018104023012
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -398.7006800455136
          powers: {beta: 2, aileron: 1}
        - coefficient: 1033.140798233727
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -869.3886093426563
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 236.14025219819575
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -20.7384563820196
          powers: {aileron: 1}
        - coefficient: 34.86919368777376
          powers: {alpha: 1, aileron: 1}
        - coefficient: -14.659252582058583
          powers: {alpha: 2, aileron: 1}
        - coefficient: 635.5213300905833
          powers: {beta: 4, aileron: 1}
        - coefficient: -1670.6989603852735
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1433.3588111764002
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -399.87511540897293
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -65.69776946293075
          powers: {aileron: 1}
        - coefficient: 139.38294671103674
          powers: {alpha: 1, aileron: 1}
        - coefficient: -96.90255897220104
          powers: {alpha: 2, aileron: 1}
        - coefficient: 280.88401498627206
          powers: {beta: 2, aileron: 1}
        - coefficient: -418.47422265382426
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1504.0664222116563
          powers: {beta: 6, aileron: 1}
        - coefficient: 2855.0370405272165
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -1745.2847124642622
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 337.63155013240805
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 154.87521364300312
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 21.92788925118579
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
      - - coefficient: 0.15404936447909678
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.23911218040786864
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
      - - coefficient: -0.45482921824913874
          powers: {aileron: 1}
        - coefficient: -4.822817842151835
          powers: {alpha: 1, aileron: 1}
        - coefficient: -14.967365903905948
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.1537277773443052
          powers: {aileron: 1}
        - coefficient: -7.009153822390272
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.060832550897016675
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.4513133142455326
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 10.166556892326188
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 4.049728556533557
          powers: {aileron: 1}
        - coefficient: -38.16947621066653
          powers: {alpha: 1, aileron: 1}
        - coefficient: 138.9148381008996
          powers: {alpha: 2, aileron: 1}
        - coefficient: -202.89485961291695
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.22706151108570263
          powers: {aileron: 1}
        - coefficient: 0.10798592980085567
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.01673280806887285
          powers: {aileron: 1}
      - - coefficient: -0.18339740873267063
          powers: {aileron: 1}
        - coefficient: 0.33706157382662505
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -2.185063284334348
          powers: {aileron: 1}
        - coefficient: 5.724354223281926
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3.8901586042454865
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.14275300507921157
          powers: {beta: 2, aileron: 1}
      - - coefficient: 6.0668309140754895
          powers: {aileron: 1}
        - coefficient: -13.13335238635971
          powers: {alpha: 1, aileron: 1}
        - coefficient: 7.113536837277859
          powers: {alpha: 2, aileron: 1}
        - coefficient: 46.32375008079725
          powers: {beta: 2, aileron: 1}
        - coefficient: -152.32390213554987
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 170.68697002965195
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -64.55039993793201
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -290.4685882948331
          powers: {beta: 4, aileron: 1}
        - coefficient: 946.4265740509308
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1036.9473440529082
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 381.0037553082044
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -19.303804117605488
          powers: {beta: 6, aileron: 1}
        - coefficient: 41.786390453328806
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -22.42953203164682
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: -395.61329960858495
          powers: {beta: 2, aileron: 1}
        - coefficient: 1050.8082690313145
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -917.6985635019871
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -13.901410324990676
          powers: {aileron: 1}
        - coefficient: 23.570032114907956
          powers: {alpha: 1, aileron: 1}
        - coefficient: -10.000701182879586
          powers: {alpha: 2, aileron: 1}
        - coefficient: 593.4502427617962
          powers: {beta: 4, aileron: 1}
        - coefficient: -1655.8732882216975
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1510.675740514129
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -451.5549022093644
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 263.19126889819506
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 201.70751175287072
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.3981965397226106
          powers: {aileron: 1}
        - coefficient: -1538.6244208172616
          powers: {beta: 6, aileron: 1}
        - coefficient: 3211.7930906314245
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -2174.4127945041105
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 472.4149098671952
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -319.26927374568436
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.933115101935398
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.8329131152606568
          powers: {alpha: 2, aileron: 1}
        - coefficient: 126.13256861155968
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
      - - coefficient: 0.45482921824913874
          powers: {aileron: 1}
        - coefficient: 4.822817842151835
          powers: {alpha: 1, aileron: 1}
        - coefficient: 14.967365903905948
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.1537277773443052
          powers: {aileron: 1}
        - coefficient: 7.009153822390272
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.060832550897016675
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.4513133142455326
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -10.166556892326188
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -4.049728556533557
          powers: {aileron: 1}
        - coefficient: 38.16947621066653
          powers: {alpha: 1, aileron: 1}
        - coefficient: -138.9148381008996
          powers: {alpha: 2, aileron: 1}
        - coefficient: 202.89485961291695
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.22706151108570263
          powers: {aileron: 1}
        - coefficient: -0.10798592980085567
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.01673280806887285
          powers: {aileron: 1}
      - - coefficient: 0.18339740873267063
          powers: {aileron: 1}
        - coefficient: -0.33706157382662505
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 2.185063284334348
          powers: {aileron: 1}
        - coefficient: -5.724354223281926
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.8901586042454865
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.14275300507921157
          powers: {beta: 2, aileron: 1}
      - - coefficient: -6.0668309140754895
          powers: {aileron: 1}
        - coefficient: 13.13335238635971
          powers: {alpha: 1, aileron: 1}
        - coefficient: -7.113536837277859
          powers: {alpha: 2, aileron: 1}
        - coefficient: -46.32375008079725
          powers: {beta: 2, aileron: 1}
        - coefficient: 152.32390213554987
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -170.68697002965195
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 64.55039993793201
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 290.4685882948331
          powers: {beta: 4, aileron: 1}
        - coefficient: -946.4265740509308
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1036.9473440529082
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -381.0037553082044
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 19.303804117605488
          powers: {beta: 6, aileron: 1}
        - coefficient: -41.786390453328806
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 22.42953203164682
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: 395.61329960858495
          powers: {beta: 2, aileron: 1}
        - coefficient: -1050.8082690313145
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 917.6985635019871
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 13.901410324990676
          powers: {aileron: 1}
        - coefficient: -23.570032114907956
          powers: {alpha: 1, aileron: 1}
        - coefficient: 10.000701182879586
          powers: {alpha: 2, aileron: 1}
        - coefficient: -593.4502427617962
          powers: {beta: 4, aileron: 1}
        - coefficient: 1655.8732882216975
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1510.675740514129
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 451.5549022093644
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -263.19126889819506
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -201.70751175287072
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.3981965397226106
          powers: {aileron: 1}
        - coefficient: 1538.6244208172616
          powers: {beta: 6, aileron: 1}
        - coefficient: -3211.7930906314245
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 2174.4127945041105
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -472.4149098671952
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 319.26927374568436
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.933115101935398
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.8329131152606568
          powers: {alpha: 2, aileron: 1}
        - coefficient: -126.13256861155968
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
      - - coefficient: 86.89169047608944
          powers: {beta: 3, rudder: 1}
        - coefficient: -288.6418425488994
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 320.0838753388931
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -118.31337683466326
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: -82.57173265659584
          powers: {beta: 1, rudder: 1}
        - coefficient: 230.1062968963885
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -211.42993020225117
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 64.09787926285705
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 25.371714619795064
          powers: {beta: 1, rudder: 1}
        - coefficient: -45.64001277602131
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 20.248638807774473
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1.1375506361931704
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
      - - coefficient: 0.03958568660467768
          powers: {rudder: 1}
      - - coefficient: 0.03788285602990604
          powers: {rudder: 1}
      - - coefficient: 0.06362162466717892
          powers: {rudder: 1}
      - - coefficient: 0.038720481106570115
          powers: {rudder: 1}
      - - coefficient: 0.029679402669539726
          powers: {rudder: 1}
      - - coefficient: 0.02049179751590873
          powers: {rudder: 1}
      - - coefficient: 0.016604503169082508
          powers: {rudder: 1}
      - - coefficient: 97.89340377651814
          powers: {beta: 2, rudder: 1}
        - coefficient: -326.5401047199596
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 363.0195805705352
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -134.4056845005305
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 0.013069125495819947
          powers: {rudder: 1}
        - coefficient: -0.016917046547742794
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -448.23870890114114
          powers: {beta: 2, rudder: 1}
        - coefficient: 1222.964276556482
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -1103.912146145619
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 329.7754862275464
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 633.7406077795399
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.0011825701393929607
          powers: {rudder: 1}
        - coefficient: -0.02362363753552947
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1697.1519057261833
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 1509.400201248099
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -445.82124849012195
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: 307.4703833597922
          powers: {beta: 2, rudder: 1}
        - coefficient: -518.9676510366857
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 218.2579305345392
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -520.688123062046
          powers: {beta: 4, rudder: 1}
        - coefficient: 857.3469655836806
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -353.15973697066346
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
      - - coefficient: -0.03958568660467768
          powers: {rudder: 1}
      - - coefficient: -0.03788285602990604
          powers: {rudder: 1}
      - - coefficient: -0.06362162466717892
          powers: {rudder: 1}
      - - coefficient: -0.038720481106570115
          powers: {rudder: 1}
      - - coefficient: -0.029679402669539726
          powers: {rudder: 1}
      - - coefficient: -0.02049179751590873
          powers: {rudder: 1}
      - - coefficient: -0.016604503169082508
          powers: {rudder: 1}
      - - coefficient: -97.89340377651814
          powers: {beta: 2, rudder: 1}
        - coefficient: 326.5401047199596
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -363.0195805705352
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 134.4056845005305
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.013069125495819947
          powers: {rudder: 1}
        - coefficient: 0.016917046547742794
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 448.23870890114114
          powers: {beta: 2, rudder: 1}
        - coefficient: -1222.964276556482
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1103.912146145619
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -329.7754862275464
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -633.7406077795399
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.0011825701393929607
          powers: {rudder: 1}
        - coefficient: 0.02362363753552947
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1697.1519057261833
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -1509.400201248099
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 445.82124849012195
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: -307.4703833597922
          powers: {beta: 2, rudder: 1}
        - coefficient: 518.9676510366857
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -218.2579305345392
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 520.688123062046
          powers: {beta: 4, rudder: 1}
        - coefficient: -857.3469655836806
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 353.15973697066346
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
      - - coefficient: 0.025759305886819624
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.02670435205804216
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.04177318546454393
          powers: {beta: 1, rudder: 1}
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -30.682258846260055
          powers: {beta: 5, rudder: 1}
        - coefficient: 56.435659012750044
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -25.706814967886437
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 10.190882882451175
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.7471906147927658
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -21.89384916995951
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 13.55253526968883
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 6.0259772876993125
          powers: {beta: 1, rudder: 1}
        - coefficient: -19.879332876221977
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 21.108477436779232
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -7.272489687181578
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 5.2383643025828635
          powers: {beta: 5, rudder: 1}
        - coefficient: -9.343060975576492
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 4.104841095271409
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
      - - coefficient: -0.0501221794951674
          powers: {rudder: 1}
      - - coefficient: -0.039424180064067796
          powers: {rudder: 1}
      - - coefficient: -0.07106726255127423
          powers: {rudder: 1}
      - - coefficient: -0.0006655318975542177
          powers: {rudder: 1}
        - coefficient: -0.12707531455503307
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.0002075197898138136
          powers: {rudder: 1}
        - coefficient: -0.04967832226031762
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.020267424966193107
          powers: {rudder: 1}
      - - coefficient: -0.08281439996968648
          powers: {rudder: 1}
        - coefficient: 0.07613128941220991
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.033237087555871216
          powers: {rudder: 1}
        - coefficient: 0.025410958721480418
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -221.32785495772077
          powers: {beta: 6, rudder: 1}
        - coefficient: 575.6208856977184
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -498.9659417217549
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 143.76029450223245
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 0.05681906080735432
          powers: {rudder: 1}
        - coefficient: -0.045473479821079694
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.0177150002557958
          powers: {beta: 2, rudder: 1}
        - coefficient: -5.174420839481847
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 6.445586766060647
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -2.2795448364644155
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 0.01154734546214045
          powers: {rudder: 1}
        - coefficient: 210.27857624667655
          powers: {beta: 6, rudder: 1}
        - coefficient: -317.0579793971077
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 119.45864894403253
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -71.95919287623258
          powers: {beta: 2, rudder: 1}
        - coefficient: 115.43361169347219
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -53.41174002599861
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 5.430043863176123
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
      - - coefficient: 0.0501221794951674
          powers: {rudder: 1}
      - - coefficient: 0.039424180064067796
          powers: {rudder: 1}
      - - coefficient: 0.07106726255127423
          powers: {rudder: 1}
      - - coefficient: 0.0006655318975542177
          powers: {rudder: 1}
        - coefficient: 0.12707531455503307
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.0002075197898138136
          powers: {rudder: 1}
        - coefficient: 0.04967832226031762
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.020267424966193107
          powers: {rudder: 1}
      - - coefficient: 0.08281439996968648
          powers: {rudder: 1}
        - coefficient: -0.07613128941220991
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.033237087555871216
          powers: {rudder: 1}
        - coefficient: -0.025410958721480418
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 221.32785495772077
          powers: {beta: 6, rudder: 1}
        - coefficient: -575.6208856977184
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 498.9659417217549
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -143.76029450223245
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: -0.05681906080735432
          powers: {rudder: 1}
        - coefficient: 0.045473479821079694
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.0177150002557958
          powers: {beta: 2, rudder: 1}
        - coefficient: 5.174420839481847
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -6.445586766060647
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 2.2795448364644155
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -0.01154734546214045
          powers: {rudder: 1}
        - coefficient: -210.27857624667655
          powers: {beta: 6, rudder: 1}
        - coefficient: 317.0579793971077
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -119.45864894403253
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 71.95919287623258
          powers: {beta: 2, rudder: 1}
        - coefficient: -115.43361169347219
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 53.41174002599861
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -5.430043863176123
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
    - kind: blended
      name: CZ_elevator-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.01905599267414642
          powers: {elevator: 1}
        - coefficient: 0.9934191472868078
          powers: {beta: 5, elevator: 1}
      - - coefficient: -0.15198976060207653
          powers: {elevator: 1}
        - coefficient: 0.5968867529956392
          powers: {beta: 3, elevator: 1}
      - - coefficient: -0.0594880169733593
          powers: {elevator: 1}
        - coefficient: 0.4561853294395629
          powers: {beta: 2, elevator: 1}
      - - coefficient: 0.7675700521190079
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.05905662876484806
          powers: {elevator: 1}
      - - coefficient: 0.8285228820293626
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.15789859496886255
          powers: {elevator: 1}
      - - coefficient: -0.09884859030290286
          powers: {elevator: 1}
        - coefficient: 0.29672646856963925
          powers: {beta: 2, elevator: 1}
      - - coefficient: 0.2870563317459375
          powers: {elevator: 1}
        - coefficient: -0.5536025688079815
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -1.5837992987305067
          powers: {elevator: 1}
        - coefficient: 7.199959199294128
          powers: {beta: 6, elevator: 1}
        - coefficient: -7.34178535779989
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -3.741635738576357
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.049771137821202
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.773439018737796
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.4037066384771366
          powers: {beta: 2, elevator: 1}
      - - coefficient: 0.9239194798271539
          powers: {beta: 6, elevator: 1}
        - coefficient: 17.07289656628768
          powers: {elevator: 1}
        - coefficient: -32.136003696121655
          powers: {alpha: 1, elevator: 1}
        - coefficient: 9.57024438606111
          powers: {beta: 4, elevator: 1}
        - coefficient: -15.73528345295286
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 14.865075330669123
          powers: {alpha: 2, elevator: 1}
        - coefficient: -49.41312991460754
          powers: {beta: 2, elevator: 1}
        - coefficient: 91.67506672587089
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -40.34495486758123
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.20600631839779798
          powers: {beta: 1, elevator: 1}
      - - coefficient: -72.37760486764628
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.273842309172123
          powers: {elevator: 1}
        - coefficient: -21.903091243394066
          powers: {alpha: 1, elevator: 1}
        - coefficient: 201.99192106495354
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -9.3434513078029
          powers: {beta: 4, elevator: 1}
        - coefficient: -163.01929894527814
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 39.419178505477504
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 10.909524280046876
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.34026740908578046
          powers: {beta: 1, elevator: 1}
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
      - coefficient: -7.949636074884759
        powers: {alpha: 5, elevator: 1}
      - coefficient: -1.9991554351762733
        powers: {alpha: 7, elevator: 1}
      - coefficient: 3.155093685191348
        powers: {alpha: 3, elevator: 1}
      - coefficient: -0.04343903557594143
        powers: {alpha: 5, beta: 1, elevator: 1}
      - coefficient: -2.0096079167320013
        powers: {alpha: 1, beta: 4, elevator: 1}
      - coefficient: -3.4644872744053647
        powers: {alpha: 5, beta: 6, elevator: 1}
      - coefficient: 7.393940241852249
        powers: {alpha: 6, elevator: 1}
      - coefficient: -0.48714975446240116
        powers: {alpha: 1, elevator: 1}
      - coefficient: 0.3074118583833518
        powers: {alpha: 7, beta: 2, elevator: 1}
      - coefficient: 8.34427441164658
        powers: {alpha: 2, beta: 6, elevator: 1}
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
      - - coefficient: -0.027909001781084915
          powers: {aileron: 1}
      - - coefficient: -0.028705179670292614
          powers: {aileron: 1}
        - coefficient: 0.32308500066465246
          powers: {alpha: 1, aileron: 1}
      - []
      - []
      - []
      - []
      - - coefficient: 0.051336797974156356
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.0509294068067281
          powers: {aileron: 1}
        - coefficient: -31.08657407050387
          powers: {beta: 2, aileron: 1}
        - coefficient: 99.19517889180885
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -104.90128620224553
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 36.776086695828795
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.05561573871034426
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 2.684493690712303
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.1258533903943793
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.24772345917657826
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.025988765157615636
          powers: {aileron: 1}
      - - coefficient: -0.18462963696128776
          powers: {aileron: 1}
        - coefficient: 1.3863900858380798
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.1712380443648295
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.3800994784349545
          powers: {alpha: 1, beta: 2, aileron: 1}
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
      - - coefficient: 1.6339302799150976
          powers: {beta: 5, aileron: 1}
        - coefficient: 21.39430639808367
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.23347800707115302
          powers: {beta: 3, aileron: 1}
        - coefficient: -2.456214432892543
          powers: {beta: 5, aileron: 1}
        - coefficient: 24.164151212481503
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.7485380376383175
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.8707864763625379
          powers: {beta: 1, aileron: 1}
        - coefficient: 6.579427726567994
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -10.428809095526542
          powers: {beta: 1, aileron: 1}
        - coefficient: 27.605449758861404
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -37.71553856016685
          powers: {beta: 1, aileron: 1}
        - coefficient: 67.43705997887417
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 89.07667336226604
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -170.85399173208106
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 19.553768604438446
          powers: {beta: 1, aileron: 1}
        - coefficient: -6.150543288835023
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -65.50324318918254
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 53.45025984139027
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -27.581249680141728
          powers: {beta: 1, aileron: 1}
        - coefficient: 75.29431558833058
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -66.47858231064014
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 18.69223265168019
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 341.92891247673396
          powers: {beta: 3, aileron: 1}
        - coefficient: -907.4319267530967
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 770.440415760284
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -205.23715162327494
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -11.666621537716988
          powers: {beta: 5, aileron: 1}
        - coefficient: -193.51688279662153
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 449.40471175363217
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -243.97544226467963
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 105.257288741616
          powers: {beta: 1, aileron: 1}
        - coefficient: -218.3506198333244
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -219.3528888430777
          powers: {beta: 3, aileron: 1}
        - coefficient: 370.62980028552795
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 135.55914686582636
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -21.239172046540972
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 261.25091458956405
          powers: {beta: 5, aileron: 1}
        - coefficient: -460.583666627402
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 204.85116135436078
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -138.22798888652503
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -17.53414514623144
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -86.55468488725056
          powers: {beta: 1, aileron: 1}
        - coefficient: 1245.6092302333893
          powers: {beta: 3, aileron: 1}
        - coefficient: -2410.2406861872423
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1604.10213979175
          powers: {beta: 5, aileron: 1}
        - coefficient: 118.31456531686096
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -38.39135367737172
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3175.084351600867
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2059.7727626947362
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 435.9049088585385
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1526.4868150247837
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -315.98340552294496
          powers: {alpha: 3, beta: 3, aileron: 1}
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
      - - coefficient: -1.6339302799150976
          powers: {beta: 5, aileron: 1}
        - coefficient: -21.39430639808367
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.23347800707115302
          powers: {beta: 3, aileron: 1}
        - coefficient: 2.456214432892543
          powers: {beta: 5, aileron: 1}
        - coefficient: -24.164151212481503
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.7485380376383175
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.8707864763625379
          powers: {beta: 1, aileron: 1}
        - coefficient: -6.579427726567994
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 10.428809095526542
          powers: {beta: 1, aileron: 1}
        - coefficient: -27.605449758861404
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 37.71553856016685
          powers: {beta: 1, aileron: 1}
        - coefficient: -67.43705997887417
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -89.07667336226604
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 170.85399173208106
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -19.553768604438446
          powers: {beta: 1, aileron: 1}
        - coefficient: 6.150543288835023
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 65.50324318918254
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -53.45025984139027
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 27.581249680141728
          powers: {beta: 1, aileron: 1}
        - coefficient: -75.29431558833058
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 66.47858231064014
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -18.69223265168019
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -341.92891247673396
          powers: {beta: 3, aileron: 1}
        - coefficient: 907.4319267530967
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -770.440415760284
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 205.23715162327494
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 11.666621537716988
          powers: {beta: 5, aileron: 1}
        - coefficient: 193.51688279662153
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -449.40471175363217
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 243.97544226467963
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -105.257288741616
          powers: {beta: 1, aileron: 1}
        - coefficient: 218.3506198333244
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 219.3528888430777
          powers: {beta: 3, aileron: 1}
        - coefficient: -370.62980028552795
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -135.55914686582636
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 21.239172046540972
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -261.25091458956405
          powers: {beta: 5, aileron: 1}
        - coefficient: 460.583666627402
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -204.85116135436078
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 138.22798888652503
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 17.53414514623144
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 86.55468488725056
          powers: {beta: 1, aileron: 1}
        - coefficient: -1245.6092302333893
          powers: {beta: 3, aileron: 1}
        - coefficient: 2410.2406861872423
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1604.10213979175
          powers: {beta: 5, aileron: 1}
        - coefficient: -118.31456531686096
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 38.39135367737172
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3175.084351600867
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2059.7727626947362
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -435.9049088585385
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1526.4868150247837
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 315.98340552294496
          powers: {alpha: 3, beta: 3, aileron: 1}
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
      - - coefficient: -0.5638585473168648
          powers: {aileron: 1}
        - coefficient: -2.580083694359596
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.05567615414212598
          powers: {beta: 2, aileron: 1}
      - - coefficient: 1.1629273071959914
          powers: {aileron: 1}
        - coefficient: 5.035253537097854
          powers: {alpha: 1, aileron: 1}
        - coefficient: 119.2921128564432
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.002902808299952117
          powers: {beta: 2, aileron: 1}
      - - coefficient: -6.486804148217805
          powers: {aileron: 1}
        - coefficient: 6.587289384694768
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.08691901391743645
          powers: {beta: 2, aileron: 1}
        - coefficient: 166.79788576536225
          powers: {alpha: 2, aileron: 1}
        - coefficient: -549.1049374301992
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -1.604746542959619
          powers: {aileron: 1}
        - coefficient: -0.02461637257416019
          powers: {beta: 2, aileron: 1}
        - coefficient: 10.406509756962132
          powers: {alpha: 1, aileron: 1}
        - coefficient: 36.891747440795235
          powers: {alpha: 2, aileron: 1}
        - coefficient: -134.28161296848103
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.893812978794381
          powers: {aileron: 1}
        - coefficient: 0.0963871906598738
          powers: {beta: 2, aileron: 1}
        - coefficient: 10.494100508845552
          powers: {alpha: 1, aileron: 1}
        - coefficient: -16.452199584401697
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.34132191368159576
          powers: {aileron: 1}
        - coefficient: 0.09578224770561065
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.44704156642636883
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.15086675638368202
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.29734986768045957
          powers: {aileron: 1}
        - coefficient: 0.3696866036531127
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.0461673824905298
          powers: {beta: 2, aileron: 1}
      - - coefficient: -4.6261741230959545
          powers: {aileron: 1}
        - coefficient: 13.592025234043394
          powers: {alpha: 1, aileron: 1}
        - coefficient: -13.42211409300238
          powers: {alpha: 2, aileron: 1}
        - coefficient: -2.6393227180947214
          powers: {beta: 2, aileron: 1}
        - coefficient: 5.337667995341427
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.662184063619287
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 4.434011145310107
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -1.74645140697193
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.4040434346688435
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.027685560853343137
          powers: {aileron: 1}
        - coefficient: 0.14015312544285008
          powers: {beta: 2, aileron: 1}
      - - coefficient: 1.888132013033438
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.14997244482690592
          powers: {aileron: 1}
        - coefficient: -7.36310631115473
          powers: {beta: 6, aileron: 1}
        - coefficient: 3.6486084095517324
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.14268420706884252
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
      name: Cl_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.44262326853074246
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.9650453057512873
          powers: {beta: 5, aileron: 1}
        - coefficient: 17.501431177082377
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 5.656109209232905
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 19.458055836892562
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -2.6111183204571384
          powers: {beta: 5, aileron: 1}
        - coefficient: 50.213814963906
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.18233834656168169
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.370456245102008
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -289.4660525764232
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -1.0955012212493624
          powers: {beta: 5, aileron: 1}
        - coefficient: 125.52822502387477
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1.0415472154229781
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.097996212891912
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -0.4991119593758467
          powers: {beta: 1, aileron: 1}
        - coefficient: -139.08140023710732
          powers: {beta: 5, aileron: 1}
        - coefficient: 430.08840059472476
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1022.047675463769
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -4461.458661480679
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -22.074551012098997
          powers: {beta: 3, aileron: 1}
        - coefficient: 364.51464229927427
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1905.4586460709897
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 3681.4471671682227
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 1.8432954234405579
          powers: {beta: 1, aileron: 1}
        - coefficient: -4.039409021019014
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 17.868279535249343
          powers: {beta: 5, aileron: 1}
        - coefficient: 342.41409970122044
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -709.8207851212263
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -28.41728264137897
          powers: {beta: 3, aileron: 1}
        - coefficient: -150.9316961074172
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 387.29361590113166
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 0.8731291514121393
          powers: {beta: 1, aileron: 1}
        - coefficient: -1.3828586644343748
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -25.04795997899334
          powers: {beta: 3, aileron: 1}
        - coefficient: 35.02778727540596
          powers: {beta: 5, aileron: 1}
        - coefficient: -49.341401413861746
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 36.43856869038144
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -2.8791519338093883
          powers: {beta: 3, aileron: 1}
        - coefficient: 3.924110525993389
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 16.180573589085242
          powers: {beta: 1, aileron: 1}
        - coefficient: -53.254735170660155
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 56.778796631296515
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -19.625670711476918
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -32.97888471777716
          powers: {beta: 3, aileron: 1}
        - coefficient: 103.8798470086451
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -104.34622977302108
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 33.430590104810214
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -28.683564702621656
          powers: {beta: 5, aileron: 1}
        - coefficient: 57.08208810680673
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -28.611152060588037
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -107.72405138323249
          powers: {beta: 1, aileron: 1}
        - coefficient: 251.19194856722137
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 398.71948132592826
          powers: {beta: 3, aileron: 1}
        - coefficient: -971.2200140533837
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 772.805834033933
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -189.1639810997449
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 45.149911014775164
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -199.6493450573457
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -341.3153997849082
          powers: {beta: 5, aileron: 1}
        - coefficient: 878.2918998627966
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -736.4495707517902
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 200.85850060050575
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -328.2023988218527
          powers: {beta: 3, aileron: 1}
        - coefficient: 504.3978110023589
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -194.50677174473222
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 75.5355107567126
          powers: {beta: 1, aileron: 1}
        - coefficient: -111.3279432299517
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 358.2019608564295
          powers: {beta: 5, aileron: 1}
        - coefficient: 40.62614606763595
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -559.4059379565114
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 219.6165164419346
          powers: {alpha: 2, beta: 5, aileron: 1}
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
      - - coefficient: -0.44262326853074246
          powers: {beta: 1, aileron: 1}
        - coefficient: -3.9650453057512873
          powers: {beta: 5, aileron: 1}
        - coefficient: -17.501431177082377
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -5.656109209232905
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -19.458055836892562
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 2.6111183204571384
          powers: {beta: 5, aileron: 1}
        - coefficient: -50.213814963906
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.18233834656168169
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.370456245102008
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 289.4660525764232
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 1.0955012212493624
          powers: {beta: 5, aileron: 1}
        - coefficient: -125.52822502387477
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1.0415472154229781
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.097996212891912
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.4991119593758467
          powers: {beta: 1, aileron: 1}
        - coefficient: 139.08140023710732
          powers: {beta: 5, aileron: 1}
        - coefficient: -430.08840059472476
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1022.047675463769
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 4461.458661480679
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 22.074551012098997
          powers: {beta: 3, aileron: 1}
        - coefficient: -364.51464229927427
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1905.4586460709897
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -3681.4471671682227
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -1.8432954234405579
          powers: {beta: 1, aileron: 1}
        - coefficient: 4.039409021019014
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -17.868279535249343
          powers: {beta: 5, aileron: 1}
        - coefficient: -342.41409970122044
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 709.8207851212263
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 28.41728264137897
          powers: {beta: 3, aileron: 1}
        - coefficient: 150.9316961074172
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -387.29361590113166
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -0.8731291514121393
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.3828586644343748
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 25.04795997899334
          powers: {beta: 3, aileron: 1}
        - coefficient: -35.02778727540596
          powers: {beta: 5, aileron: 1}
        - coefficient: 49.341401413861746
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -36.43856869038144
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 2.8791519338093883
          powers: {beta: 3, aileron: 1}
        - coefficient: -3.924110525993389
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -16.180573589085242
          powers: {beta: 1, aileron: 1}
        - coefficient: 53.254735170660155
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -56.778796631296515
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 19.625670711476918
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 32.97888471777716
          powers: {beta: 3, aileron: 1}
        - coefficient: -103.8798470086451
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 104.34622977302108
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -33.430590104810214
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 28.683564702621656
          powers: {beta: 5, aileron: 1}
        - coefficient: -57.08208810680673
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 28.611152060588037
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 107.72405138323249
          powers: {beta: 1, aileron: 1}
        - coefficient: -251.19194856722137
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -398.71948132592826
          powers: {beta: 3, aileron: 1}
        - coefficient: 971.2200140533837
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -772.805834033933
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 189.1639810997449
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -45.149911014775164
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 199.6493450573457
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 341.3153997849082
          powers: {beta: 5, aileron: 1}
        - coefficient: -878.2918998627966
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 736.4495707517902
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -200.85850060050575
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 328.2023988218527
          powers: {beta: 3, aileron: 1}
        - coefficient: -504.3978110023589
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 194.50677174473222
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -75.5355107567126
          powers: {beta: 1, aileron: 1}
        - coefficient: 111.3279432299517
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -358.2019608564295
          powers: {beta: 5, aileron: 1}
        - coefficient: -40.62614606763595
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 559.4059379565114
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -219.6165164419346
          powers: {alpha: 2, beta: 5, aileron: 1}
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
    - kind: polynomial
      name: Cm_elevator-10
      terms:
      - coefficient: 2.5328277801838057
        powers: {alpha: 7, elevator: 1}
      - coefficient: -0.5686991921664114
        powers: {elevator: 1}
      - coefficient: 1.1606133575265034
        powers: {beta: 2, elevator: 1}
      - coefficient: 54.891336016889646
        powers: {alpha: 4, elevator: 1}
      - coefficient: -10.380978427987028
        powers: {alpha: 1, beta: 2, elevator: 1}
      - coefficient: 2643.836002911091
        powers: {alpha: 4, beta: 2, elevator: 1}
      - coefficient: -26.816637904608992
        powers: {alpha: 5, elevator: 1}
      - coefficient: 2.13591402716291
        powers: {alpha: 1, elevator: 1}
      - coefficient: -38.06303926108578
        powers: {alpha: 3, elevator: 1}
      - coefficient: -3.322326222892984
        powers: {beta: 4, elevator: 1}
      - coefficient: -4174.812802613075
        powers: {alpha: 4, beta: 4, elevator: 1}
      - coefficient: 182.99174855995423
        powers: {alpha: 2, beta: 2, elevator: 1}
      - coefficient: 4992.399312930363
        powers: {alpha: 5, beta: 4, elevator: 1}
      - coefficient: -1055.121522173517
        powers: {alpha: 3, beta: 2, elevator: 1}
      - coefficient: 593.0046378996827
        powers: {alpha: 7, beta: 4, elevator: 1}
      - coefficient: 18.185902605614153
        powers: {alpha: 1, beta: 4, elevator: 1}
      - coefficient: -262.15420254137115
        powers: {alpha: 2, beta: 4, elevator: 1}
      - coefficient: -2793.1537638024997
        powers: {alpha: 6, beta: 4, elevator: 1}
      - coefficient: 1626.0910753684118
        powers: {alpha: 3, beta: 4, elevator: 1}
      - coefficient: 0.07315524380532981
        powers: {beta: 1, elevator: 1}
      - coefficient: -5.426769412366345
        powers: {alpha: 1, beta: 3, elevator: 1}
      - coefficient: 10.191031765664482
        powers: {alpha: 2, beta: 3, elevator: 1}
      - coefficient: 1.7810638970638832
        powers: {beta: 5, elevator: 1}
      - coefficient: -4.6568539199225185
        powers: {alpha: 3, beta: 3, elevator: 1}
      - coefficient: -2.4502426727585385
        powers: {alpha: 1, beta: 5, elevator: 1}
      - coefficient: 0.19950197371177417
        powers: {alpha: 7, beta: 5, elevator: 1}
      - coefficient: 1746.9009221668196
        powers: {alpha: 6, beta: 2, elevator: 1}
      - coefficient: 5.245863533435857
        powers: {alpha: 2, elevator: 1}
      - coefficient: -3134.873110957019
        powers: {alpha: 5, beta: 2, elevator: 1}
      - coefficient: -370.0473248180475
        powers: {alpha: 7, beta: 2, elevator: 1}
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
      name: Cm_elevator+10
      terms:
      - coefficient: 0.07253753332700341
        powers: {alpha: 2, beta: 1, elevator: 1}
      - coefficient: 314.80522029934644
        powers: {alpha: 7, beta: 2, elevator: 1}
      - coefficient: 9.335894562253706
        powers: {alpha: 3, elevator: 1}
      - coefficient: 122.08148781679849
        powers: {alpha: 2, beta: 5, elevator: 1}
      - coefficient: -1520.2996756474884
        powers: {alpha: 6, beta: 2, elevator: 1}
      - coefficient: -1221.5980373003467
        powers: {alpha: 3, beta: 4, elevator: 1}
      - coefficient: 3814.252578511797
        powers: {alpha: 4, beta: 4, elevator: 1}
      - coefficient: -18.062342472219896
        powers: {alpha: 1, beta: 2, elevator: 1}
      - coefficient: -4723.180612037926
        powers: {alpha: 5, beta: 4, elevator: 1}
      - coefficient: 207.15326824440172
        powers: {alpha: 6, beta: 5, elevator: 1}
      - coefficient: -51.31906866836316
        powers: {alpha: 2, beta: 2, elevator: 1}
      - coefficient: 8.980125031312687
        powers: {alpha: 7, elevator: 1}
      - coefficient: -45.99349983802136
        powers: {alpha: 4, elevator: 1}
      - coefficient: -0.7929391640031381
        powers: {beta: 2, elevator: 1}
      - coefficient: -2.385955949040799
        powers: {beta: 5, elevator: 1}
      - coefficient: -0.12089393348535868
        powers: {alpha: 7, beta: 3, elevator: 1}
      - coefficient: -469.22322372673966
        powers: {alpha: 3, beta: 5, elevator: 1}
      - coefficient: -0.058508336072898945
        powers: {elevator: 1}
      - coefficient: -41.654409929557694
        powers: {alpha: 6, elevator: 1}
      - coefficient: 68.80412385803041
        powers: {alpha: 5, elevator: 1}
      - coefficient: 839.7006302207278
        powers: {alpha: 3, beta: 2, elevator: 1}
      - coefficient: -2328.9201886034552
        powers: {alpha: 4, beta: 2, elevator: 1}
      - coefficient: 2768.701382294764
        powers: {alpha: 5, beta: 2, elevator: 1}
      - coefficient: 32.59733755257244
        powers: {alpha: 1, beta: 4, elevator: 1}
      - coefficient: -549.6677354889384
        powers: {alpha: 7, beta: 4, elevator: 1}
      - coefficient: 3.7454902329739883
        powers: {beta: 4, elevator: 1}
      - coefficient: 2636.647763414655
        powers: {alpha: 6, beta: 4, elevator: 1}
      - coefficient: -30.548808624177653
        powers: {alpha: 7, beta: 5, elevator: 1}
      - coefficient: 721.0844112454281
        powers: {alpha: 4, beta: 5, elevator: 1}
      - coefficient: -549.7759526293337
        powers: {alpha: 5, beta: 5, elevator: 1}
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
    - kind: polynomial
      name: Cm_aileron+-10sat
      terms:
      - coefficient: -0.2524291677442227
        powers: {alpha: 7, beta: 1, aileron: 1}
      - coefficient: 1.2465562030835706
        powers: {alpha: 5, beta: 3, aileron: 1}
      - coefficient: -1.1706553652903677
        powers: {alpha: 4, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
    - kind: polynomial
      name: Cm_aileron+-10pos
      terms:
      - coefficient: 1086.309049487118
        powers: {alpha: 7, beta: 6, aileron: 1}
      - coefficient: 0.8971512667332068
        powers: {alpha: 1, aileron: 1}
      - coefficient: -203.75379809679978
        powers: {alpha: 7, beta: 4, aileron: 1}
      - coefficient: 260.98444380982386
        powers: {alpha: 2, beta: 2, aileron: 1}
      - coefficient: -302.50568957872514
        powers: {alpha: 2, beta: 6, aileron: 1}
      - coefficient: -1256.7338609547717
        powers: {alpha: 3, beta: 2, aileron: 1}
      - coefficient: 9154.76880165844
        powers: {alpha: 5, beta: 6, aileron: 1}
      - coefficient: -7677.705729426854
        powers: {alpha: 4, beta: 6, aileron: 1}
      - coefficient: -37.4402781254241
        powers: {alpha: 1, beta: 6, aileron: 1}
      - coefficient: 524.6791131169063
        powers: {alpha: 6, beta: 4, aileron: 1}
      - coefficient: -331.2346179970817
        powers: {alpha: 5, beta: 4, aileron: 1}
      - coefficient: -30.381866616083286
        powers: {alpha: 1, beta: 2, aileron: 1}
      - coefficient: -0.329219677326751
        powers: {aileron: 1}
      - coefficient: -3330.795506718383
        powers: {alpha: 5, beta: 2, aileron: 1}
      - coefficient: 4.624165742033692
        powers: {alpha: 5, aileron: 1}
      - coefficient: 6.41724104584348
        powers: {beta: 4, aileron: 1}
      - coefficient: 2886.0270641637394
        powers: {alpha: 3, beta: 6, aileron: 1}
      - coefficient: -334.4686281465284
        powers: {alpha: 7, beta: 2, aileron: 1}
      - coefficient: 1733.058588455631
        powers: {alpha: 6, beta: 2, aileron: 1}
      - coefficient: 2960.1565005267207
        powers: {alpha: 4, beta: 2, aileron: 1}
      - coefficient: -2.122089931079277
        powers: {alpha: 6, aileron: 1}
      - coefficient: -5109.588052916704
        powers: {alpha: 6, beta: 6, aileron: 1}
      - coefficient: -3.9649031808903694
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
    - kind: polynomial
      name: Cm_aileron+-10neg
      terms:
      - coefficient: -1086.309049487118
        powers: {alpha: 7, beta: 6, aileron: 1}
      - coefficient: -0.8971512667332068
        powers: {alpha: 1, aileron: 1}
      - coefficient: 203.75379809679978
        powers: {alpha: 7, beta: 4, aileron: 1}
      - coefficient: -260.98444380982386
        powers: {alpha: 2, beta: 2, aileron: 1}
      - coefficient: 302.50568957872514
        powers: {alpha: 2, beta: 6, aileron: 1}
      - coefficient: 1256.7338609547717
        powers: {alpha: 3, beta: 2, aileron: 1}
      - coefficient: -9154.76880165844
        powers: {alpha: 5, beta: 6, aileron: 1}
      - coefficient: 7677.705729426854
        powers: {alpha: 4, beta: 6, aileron: 1}
      - coefficient: 37.4402781254241
        powers: {alpha: 1, beta: 6, aileron: 1}
      - coefficient: -524.6791131169063
        powers: {alpha: 6, beta: 4, aileron: 1}
      - coefficient: 331.2346179970817
        powers: {alpha: 5, beta: 4, aileron: 1}
      - coefficient: 30.381866616083286
        powers: {alpha: 1, beta: 2, aileron: 1}
      - coefficient: 0.329219677326751
        powers: {aileron: 1}
      - coefficient: 3330.795506718383
        powers: {alpha: 5, beta: 2, aileron: 1}
      - coefficient: -4.624165742033692
        powers: {alpha: 5, aileron: 1}
      - coefficient: -6.41724104584348
        powers: {beta: 4, aileron: 1}
      - coefficient: -2886.0270641637394
        powers: {alpha: 3, beta: 6, aileron: 1}
      - coefficient: 334.4686281465284
        powers: {alpha: 7, beta: 2, aileron: 1}
      - coefficient: -1733.058588455631
        powers: {alpha: 6, beta: 2, aileron: 1}
      - coefficient: -2960.1565005267207
        powers: {alpha: 4, beta: 2, aileron: 1}
      - coefficient: 2.122089931079277
        powers: {alpha: 6, aileron: 1}
      - coefficient: 5109.588052916704
        powers: {alpha: 6, beta: 6, aileron: 1}
      - coefficient: 3.9649031808903694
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
