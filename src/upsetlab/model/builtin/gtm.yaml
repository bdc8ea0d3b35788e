# NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF, alpha -5..85 deg, beta +-45 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py gtm   (about 156 s)
# Identified from the reference table model 'gtm-tables' (data in ../shared/data,
# not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward
# selection, fewest terms meeting an error budget per part); parts the stall makes too
# nonlinear for one polynomial are Gaussian-blended in alpha (pieces fitted in alpha-c_i).
# Validity box (rad; rates non-dimensional): alpha [-0.08727, 1.484], beta [-0.7854, 0.7854], p_hat [-0.107, 0.107], q_hat [-0.0075, 0.0075], r_hat [-0.112, 0.112], elevator [-0.5236, 0.3491], aileron [-0.3491, 0.3491], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 20.41 %, 722 terms, cond 9707  (static:b158, elevator:b414, aileron:p30, rudder:p30, q_hat:b90)
#   CY: 43.73 %, 155 terms, cond 49818  (static:b42, aileron:p30, rudder:p30, p_hat:b39, r_hat:p14)
#   CZ: 3.21 %, 533 terms, cond 521  (static:b111, elevator:b356, aileron:b23, rudder:p4, q_hat:b39)
#   Cl: 17.79 %, 254 terms, cond 4324  (static:b79, aileron:p30, rudder:p30, p_hat:b65, r_hat:b50)
#   Cm: 6.23 %, 675 terms, cond 2025  (static:b153, elevator:b395, aileron:b57, rudder:p30, q_hat:b40)
#   Cn: 40.92 %, 320 terms, cond 35746  (static:b118, aileron:b60, rudder:p30, p_hat:b52, r_hat:b60)
# Damage increments (fraction parameter damage.<name>), identified over alpha -5..30 deg, beta +-15 deg (inputs held there); rms error of each
# case's total increment there, % of the rms coefficient (its share):
#   rudder: CX 6.23 (16.5), CY 8.43 (43.3), CZ 0.98 (1.0), Cl 4.42 (20.4), Cm 3.18 (4.5), Cn 4.30 (80.7)
#   vertical_tail: CX 7.14 (21.6), CY 6.36 (62.4), CZ 1.38 (1.4), Cl 4.71 (31.8), Cm 4.11 (5.6), Cn 4.56 (119.9)
#   left_outboard_flap: CX 5.00 (12.8), CY 2.42 (2.4), CZ 1.69 (5.8), Cl 4.15 (35.8), Cm 2.62 (5.8), Cn 3.02 (4.4)
#   left_wingtip: CX 7.55 (19.3), CY 5.80 (5.8), CZ 2.36 (6.0), Cl 5.55 (60.5), Cm 3.29 (9.3), Cn 3.02 (3.2)
#   left_elevator: CX 17.08 (22.0), CY 1.63 (1.6), CZ 2.41 (5.7), Cl 3.60 (3.6), Cm 3.15 (37.7), Cn 2.06 (4.2)
#   left_stabilizer: CX 8.95 (17.4), CY 2.75 (2.7), CZ 1.99 (9.0), Cl 3.19 (13.0), Cm 3.48 (57.9), Cn 2.99 (7.0)
#   (198 terms in all damage increments)
# Total 2659 terms. Mass, geometry, effectors and engines as in the reference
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
      name: CX_elevator
      blend_input: alpha
      centers: [-0.08726646259971647, 0.08726646259971647, 0.22689280275926285, 0.3665191429188092, 0.5235987755982988,
        0.6632251157578453, 0.8028514559173916, 0.9424777960769379, 1.0821041362364843, 1.2566370614359172,
        1.4835298641951802]
      width: 0.07853981633974483
      pieces:
      - - coefficient: -0.09405309773368019
          powers: {elevator: 2}
        - coefficient: 0.20763485511301102
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.890378288577067
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 23.18121066603963
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.05769455912272969
          powers: {elevator: 1}
        - coefficient: -0.4865036859531515
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.6452766253634525
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.010247375840761231
          powers: {beta: 1, elevator: 1}
      - - coefficient: -0.49328408376621974
          powers: {elevator: 2}
        - coefficient: -5.69052051979294
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.08234411792581127
          powers: {elevator: 1}
        - coefficient: -0.4346993195474975
          powers: {alpha: 1, elevator: 1}
        - coefficient: -33.5741300265375
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.27540983194371127
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.28414684037319105
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -4.210720838385352
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.11498428068621515
          powers: {elevator: 2}
        - coefficient: 0.002536435244194727
          powers: {elevator: 1}
        - coefficient: 0.43462287132310673
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.14432244389179535
          powers: {beta: 2, elevator: 2}
        - coefficient: 5.906874883700765
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -0.2840305089778239
          powers: {beta: 1, elevator: 2}
      - - coefficient: 26.9197175998152
          powers: {elevator: 2}
        - coefficient: 352.02263393319424
          powers: {alpha: 1, elevator: 2}
        - coefficient: 1726.9914929304098
          powers: {alpha: 2, elevator: 2}
        - coefficient: 3012.2808228558874
          powers: {alpha: 3, elevator: 2}
        - coefficient: -0.23762726581141794
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.809560626004636
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -24.27220956199592
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.21573631860521453
          powers: {elevator: 1}
        - coefficient: -2.815800963167758
          powers: {alpha: 1, elevator: 1}
        - coefficient: -13.095773042365169
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.23617324513414842
          powers: {beta: 1, elevator: 2}
      - - coefficient: -0.13379517949571584
          powers: {elevator: 2}
        - coefficient: 0.512341012489061
          powers: {elevator: 1}
        - coefficient: 6.303554596082842
          powers: {alpha: 1, elevator: 1}
        - coefficient: 21.96526802166341
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.506227756602242
          powers: {beta: 2, elevator: 1}
        - coefficient: -6.207000628851571
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -19.230850120978946
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.04100394103087427
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.10794125853946952
          powers: {beta: 1, elevator: 2}
        - coefficient: 0.2921801494316832
          powers: {alpha: 1, beta: 1, elevator: 2}
      - - coefficient: -0.1164312242330669
          powers: {elevator: 2}
        - coefficient: -0.041666404822776205
          powers: {elevator: 1}
        - coefficient: 0.46939568388177416
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.9577798547100453
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.06205610433491636
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.7212010832101897
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.23446771256176896
          powers: {beta: 2, elevator: 2}
        - coefficient: -4.22497089359295
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: 0.1816654145200061
          powers: {elevator: 2}
        - coefficient: -0.010833327908267845
          powers: {elevator: 1}
        - coefficient: -0.04868920004349454
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.889084766198425
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.16998255032217902
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.35947018710862
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.014591480688186007
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.6669324449708095
          powers: {beta: 2, elevator: 2}
        - coefficient: -8.268435397582946
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: -0.0356074977453547
          powers: {elevator: 1}
        - coefficient: 0.75002150454653
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.005353127945243135
          powers: {elevator: 2}
        - coefficient: 0.09909700657251279
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.5643838312465808
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.048053701402939436
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.5120204904846287
          powers: {alpha: 1, beta: 1, elevator: 2}
        - coefficient: -22.101407983291548
          powers: {alpha: 2, beta: 1, elevator: 2}
        - coefficient: 134.10925809585538
          powers: {alpha: 3, beta: 1, elevator: 2}
        - coefficient: 0.17834050493820033
          powers: {beta: 2, elevator: 2}
        - coefficient: -4.68054629476272
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 22.598442120168933
          powers: {alpha: 2, beta: 2, elevator: 2}
      - - coefficient: -26.375542290186498
          powers: {elevator: 2}
        - coefficient: 0.08129122175674518
          powers: {elevator: 1}
        - coefficient: -3.8424021515124984
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.3166534348947778
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.1734197352839892
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.5222674797862874
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 416.7446934319976
          powers: {alpha: 1, elevator: 2}
        - coefficient: -2420.60664873016
          powers: {alpha: 2, elevator: 2}
        - coefficient: 7106.520809315939
          powers: {alpha: 3, elevator: 2}
      - - coefficient: -0.11128603710965518
          powers: {elevator: 2}
        - coefficient: -0.6293547863925564
          powers: {elevator: 1}
        - coefficient: 6.124939508046106
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.46223719768881283
          powers: {beta: 2, elevator: 1}
        - coefficient: -8.626947661439722
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 57.3568708451894
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -175.74519154203207
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -67.63642913808387
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.09249266664438757
          powers: {elevator: 1}
        - coefficient: 0.09692242979370651
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.698655036257888
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.4942667413501773
          powers: {elevator: 2}
        - coefficient: 31.288645920562857
          powers: {alpha: 1, elevator: 2}
        - coefficient: -85.52175895881228
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.03151976423210932
          powers: {beta: 2, elevator: 1}
      - - coefficient: 0.23397216038179555
          powers: {elevator: 1}
        - coefficient: -1.1585864133769128
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.8672490953383738
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.6347615686924142
          powers: {elevator: 2}
        - coefficient: -7.618892427722335
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.06769829248208264
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.35730476226121294
          powers: {beta: 2, elevator: 2}
      - - coefficient: -0.2578051726859061
          powers: {elevator: 1}
        - coefficient: 2.0026333533964658
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.6752256943369276
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.821673292750876
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.006932213454098992
          powers: {elevator: 2}
        - coefficient: -3.2283900646289307
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -15.183598677230062
          powers: {elevator: 2}
        - coefficient: 3.6606981193970776
          powers: {elevator: 1}
        - coefficient: -0.15093784408734137
          powers: {beta: 2, elevator: 1}
        - coefficient: 43.60240798273463
          powers: {alpha: 1, elevator: 2}
        - coefficient: -33.80360267594644
          powers: {alpha: 1, elevator: 1}
        - coefficient: 110.10481494467547
          powers: {alpha: 2, elevator: 1}
        - coefficient: -127.57919724766155
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.5251016491359465
          powers: {elevator: 2}
        - coefficient: 0.012291191422153472
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.4355136591290725
          powers: {elevator: 1}
        - coefficient: -20.727565758364772
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.99329351842447
          powers: {alpha: 1, elevator: 2}
        - coefficient: -4.868121130396238
          powers: {alpha: 2, elevator: 2}
        - coefficient: -10.230678915150568
          powers: {alpha: 2, elevator: 1}
        - coefficient: 158.6440249862799
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -3.430343824330403
          powers: {elevator: 1}
        - coefficient: 18.353168955946355
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.022512537030583084
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.720788020145445
          powers: {elevator: 2}
        - coefficient: -33.782554001742014
          powers: {alpha: 1, elevator: 2}
        - coefficient: -15.233090273050623
          powers: {alpha: 2, elevator: 2}
        - coefficient: 91.38798652470886
          powers: {alpha: 3, elevator: 2}
        - coefficient: -26.305346247478123
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2721644625489589
          powers: {beta: 1, elevator: 2}
        - coefficient: 1.4933189009915406
          powers: {alpha: 1, beta: 1, elevator: 2}
        - coefficient: -2.0209630768572424
          powers: {alpha: 2, beta: 1, elevator: 2}
      - - coefficient: 0.10822952876176574
          powers: {elevator: 1}
        - coefficient: 5.313343759736681
          powers: {elevator: 2}
        - coefficient: -20.951279495719557
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.41233249318783427
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.2871326855187666
          powers: {beta: 2, elevator: 2}
        - coefficient: 14.835028805936151
          powers: {alpha: 2, elevator: 2}
        - coefficient: 18.866960034844812
          powers: {alpha: 3, elevator: 2}
      - - coefficient: 0.06868648220807774
          powers: {elevator: 1}
        - coefficient: 0.25264545161866164
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.006047330742967633
          powers: {elevator: 2}
        - coefficient: -0.18568095387737987
          powers: {alpha: 1, elevator: 2}
        - coefficient: -1.0067416328100975
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.10890489742008282
          powers: {beta: 2, elevator: 2}
      - - coefficient: -1.9491486833160927
          powers: {elevator: 2}
        - coefficient: 0.03763089764086148
          powers: {elevator: 1}
        - coefficient: 4.303104543260847
          powers: {alpha: 1, elevator: 2}
        - coefficient: 1.8277962427113017
          powers: {beta: 2, elevator: 2}
        - coefficient: -5.164054898033271
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 0.01789926840251516
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.02397375988886377
          powers: {elevator: 2}
        - coefficient: -0.3348814668278385
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.11275979298298375
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.21970807618996427
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.05936837495202186
          powers: {beta: 2, elevator: 2}
        - coefficient: -7.537123447456914
          powers: {elevator: 1}
        - coefficient: 30.33670437740316
          powers: {alpha: 1, elevator: 1}
        - coefficient: -31.600106933570256
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2207956347888529
          powers: {beta: 1, elevator: 1}
        - coefficient: 1.032864152043933
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -1.1901458652837957
          powers: {alpha: 2, beta: 1, elevator: 1}
      - - coefficient: 5.9218440666676955
          powers: {elevator: 1}
        - coefficient: -13.441018284508347
          powers: {alpha: 1, elevator: 1}
        - coefficient: -10.659668661677443
          powers: {alpha: 2, elevator: 1}
        - coefficient: 30.22061665511484
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2.6871470799817723
          powers: {elevator: 2}
        - coefficient: 0.02618828158055859
          powers: {beta: 2, elevator: 2}
        - coefficient: 4.533827966640571
          powers: {alpha: 1, elevator: 2}
        - coefficient: 2.2775087626357817
          powers: {alpha: 2, elevator: 2}
        - coefficient: -4.503516515418322
          powers: {alpha: 3, elevator: 2}
      - - coefficient: 0.1471674216486873
          powers: {elevator: 1}
        - coefficient: -1.3312805216236645
          powers: {elevator: 2}
        - coefficient: -0.08801961425196551
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.5015629168439011
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.7648901240893438
          powers: {beta: 2, elevator: 2}
        - coefficient: 4.322125194746234
          powers: {alpha: 1, elevator: 2}
        - coefficient: -2.8799611204351363
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 0.05431201456397123
          powers: {elevator: 1}
        - coefficient: -0.03572709294329049
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.05620997510036915
          powers: {elevator: 2}
        - coefficient: 0.015488312614451038
          powers: {alpha: 1, elevator: 1}
        - coefficient: 10.19877694842451
          powers: {beta: 2, elevator: 2}
        - coefficient: -37.35142465309598
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 35.187957251736044
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: -0.3518737618314627
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.013937579815503616
          powers: {elevator: 2}
        - coefficient: -0.16327096760475343
          powers: {elevator: 1}
        - coefficient: 0.3342704157725902
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.06035496189364401
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.28214036768064554
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.022807316507538374
          powers: {beta: 1, elevator: 1}
      - - coefficient: -0.10189734454292376
          powers: {elevator: 2}
        - coefficient: 0.2668914573517292
          powers: {elevator: 1}
        - coefficient: -0.46235358480617506
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.01241782636470374
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.007845985400835328
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.39017015077540357
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.24202945967062928
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.1840988515235233
          powers: {elevator: 2}
        - coefficient: 31.94550408225231
          powers: {beta: 2, elevator: 1}
        - coefficient: -102.88519485980096
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 84.39496752774157
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 70.14651120652468
          powers: {beta: 2, elevator: 2}
        - coefficient: -225.31104561194803
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -7.06442577586878
          powers: {elevator: 1}
        - coefficient: 17.96154607733009
          powers: {alpha: 1, elevator: 1}
        - coefficient: -11.662887943042717
          powers: {alpha: 2, elevator: 1}
        - coefficient: 184.4015016915674
          powers: {alpha: 2, beta: 2, elevator: 2}
      - - coefficient: 0.15335375715042315
          powers: {elevator: 1}
        - coefficient: 0.3141216410403475
          powers: {elevator: 2}
        - coefficient: 36.77963831003433
          powers: {beta: 2, elevator: 2}
        - coefficient: -120.75054326150358
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 93.7660837857325
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: 4.445515839044758
          powers: {beta: 2, elevator: 1}
        - coefficient: -15.38635380925555
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 11.526960406539462
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.05772343692168217
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.03463089584001422
          powers: {elevator: 1}
        - coefficient: -0.25948004122014967
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.09703464752896299
          powers: {elevator: 2}
        - coefficient: 3.0980134106583144
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.036168857712267036
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.268363562567811
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: 0.05844984828493646
          powers: {elevator: 2}
        - coefficient: -0.21042566311872948
          powers: {elevator: 1}
        - coefficient: 0.1233549561832804
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.10482102955320428
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.030413641105736862
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.268703556389786
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.09926971289803949
          powers: {elevator: 2}
        - coefficient: -0.013031009124290694
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.18203380760299984
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.5655521112311017
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.11314935033433339
          powers: {elevator: 1}
        - coefficient: -0.1820364254372793
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.15182483147067788
          powers: {elevator: 2}
        - coefficient: -0.35437577357322103
          powers: {alpha: 1, elevator: 2}
        - coefficient: -10.272483490372592
          powers: {beta: 2, elevator: 1}
        - coefficient: -22.138687549586777
          powers: {beta: 2, elevator: 2}
        - coefficient: 12.795421049848237
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 27.528766786614536
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: 0.10386328913171486
          powers: {elevator: 1}
        - coefficient: -3.2562416937861633
          powers: {beta: 2, elevator: 2}
        - coefficient: 1.1497894398133914
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.2170318451927311
          powers: {elevator: 2}
        - coefficient: -2.4435464527343282
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.11107647697669007
          powers: {alpha: 1, elevator: 2}
      - - coefficient: 0.054667128841276544
          powers: {elevator: 1}
        - coefficient: -0.26833823657933065
          powers: {beta: 2, elevator: 1}
        - coefficient: 6.467181678277164
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.552613409614502
          powers: {elevator: 2}
        - coefficient: -7.441634759666635
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -0.8362986286145814
          powers: {alpha: 1, elevator: 2}
      - - coefficient: 0.0017584765691724237
          powers: {elevator: 2}
        - coefficient: -0.18616761293243633
          powers: {elevator: 1}
        - coefficient: 0.18735496168541574
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.05699360893441725
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.1982054448175843
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.01671482943980145
          powers: {beta: 1, elevator: 1}
      - - coefficient: -0.10088967381002262
          powers: {elevator: 2}
        - coefficient: 0.10017677544263424
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.06729516915302947
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.009914256858055479
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.0732414939604038
          powers: {elevator: 1}
        - coefficient: -0.09675193322456507
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.1146093097276643
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.6108789140180308
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: -11.21989320694916
          powers: {beta: 2, elevator: 2}
        - coefficient: 12.819218959682877
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -5.229386894702561
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.1343008549167094
          powers: {elevator: 2}
        - coefficient: 6.007005165273287
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -4.964890511127581
          powers: {elevator: 1}
        - coefficient: 10.912122189479526
          powers: {alpha: 1, elevator: 1}
        - coefficient: -6.088690405343276
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.12379108130346583
          powers: {elevator: 1}
        - coefficient: -2.129835183914243
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.6549039265288975
          powers: {beta: 2, elevator: 1}
        - coefficient: -5.992394686497203
          powers: {elevator: 2}
        - coefficient: -1.1971301720755132
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 14.40033912943914
          powers: {alpha: 1, elevator: 2}
        - coefficient: -8.280883072452726
          powers: {alpha: 2, elevator: 2}
      - - coefficient: 2.4180712800470086
          powers: {elevator: 2}
        - coefficient: -0.21875953746489643
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.06474948448548497
          powers: {elevator: 1}
        - coefficient: 5.048983948953461
          powers: {beta: 2, elevator: 2}
        - coefficient: -2.804309854098001
          powers: {alpha: 1, elevator: 2}
        - coefficient: -3.9620768873291725
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: 0.24266751453384483
          powers: {elevator: 2}
        - coefficient: -0.21134931880477736
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.29259690417171713
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.030700255803585753
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.06552927458803694
          powers: {elevator: 1}
        - coefficient: -0.01713852212404705
          powers: {beta: 1, elevator: 1}
      - - coefficient: 0.4518695331860806
          powers: {elevator: 2}
        - coefficient: -0.13856102269592713
          powers: {elevator: 1}
        - coefficient: 0.11197084794270885
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.5127817091784569
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.47792828127804304
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.12203511662143313
          powers: {beta: 2, elevator: 1}
      - - coefficient: -7.3075401328992715
          powers: {elevator: 2}
        - coefficient: 12.409692416448674
          powers: {alpha: 1, elevator: 2}
        - coefficient: -5.400972930457027
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.6750209952095745
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.3789967806291326
          powers: {beta: 2, elevator: 2}
        - coefficient: 3.0403859443897563
          powers: {elevator: 1}
        - coefficient: -5.142548070776606
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.155638164373711
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -5.882508209191868
          powers: {elevator: 1}
        - coefficient: -4.86355219837075
          powers: {beta: 2, elevator: 2}
        - coefficient: 1.0430973861715254
          powers: {elevator: 2}
        - coefficient: -0.32077694924230143
          powers: {alpha: 1, elevator: 2}
        - coefficient: 11.342117777173488
          powers: {alpha: 1, elevator: 1}
        - coefficient: -5.30619927794
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.1774137623719263
          powers: {beta: 2, elevator: 1}
      - - coefficient: 27.12986315079481
          powers: {elevator: 2}
        - coefficient: -0.3672976088204893
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.028575307921157606
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.08928096282688931
          powers: {elevator: 1}
        - coefficient: -49.3166875270975
          powers: {alpha: 1, elevator: 2}
        - coefficient: 22.552291458213823
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.0031633209742049384
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -16.775905483025728
          powers: {elevator: 2}
        - coefficient: 0.6545858963142552
          powers: {elevator: 1}
        - coefficient: -0.6639871227566877
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.10821531997341921
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.07624129904939615
          powers: {beta: 2, elevator: 1}
        - coefficient: 71.96626951015713
          powers: {alpha: 1, elevator: 2}
        - coefficient: -95.06111607427701
          powers: {alpha: 2, elevator: 2}
        - coefficient: 39.76415638193817
          powers: {alpha: 3, elevator: 2}
      - - coefficient: -0.024645076236345164
          powers: {elevator: 1}
        - coefficient: -0.03406109898752012
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.277031459539296
          powers: {beta: 2, elevator: 2}
        - coefficient: 1.9229432195647185
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 0.3617897940966605
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.25698682684503105
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -8.806099545838027
          powers: {elevator: 1}
        - coefficient: 15.049055723588118
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.3399652873447514
          powers: {beta: 2, elevator: 1}
        - coefficient: -6.544685260326012
          powers: {alpha: 2, elevator: 1}
        - coefficient: -15.28490955019463
          powers: {elevator: 2}
        - coefficient: 26.402774778289587
          powers: {alpha: 1, elevator: 2}
        - coefficient: -11.649082736604235
          powers: {alpha: 2, elevator: 2}
        - coefficient: 2.7424120683354567
          powers: {beta: 2, elevator: 2}
      - - coefficient: -18.097304941991492
          powers: {elevator: 2}
        - coefficient: 26.50818763092936
          powers: {alpha: 1, elevator: 2}
        - coefficient: 8.451944632790308
          powers: {beta: 2, elevator: 2}
        - coefficient: -9.365167773458069
          powers: {alpha: 2, elevator: 2}
        - coefficient: -7.388716585849864
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 0.11726163955536573
          powers: {elevator: 1}
      - - coefficient: -31.42744136741643
          powers: {elevator: 2}
        - coefficient: 49.12906040561343
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.04334826917521636
          powers: {elevator: 1}
        - coefficient: -0.18904374226773996
          powers: {beta: 2, elevator: 2}
        - coefficient: 2.993438663246843
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -19.55731182016064
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.03376259588744221
          powers: {beta: 2, elevator: 1}
      - - coefficient: -3.751752746236739
          powers: {elevator: 2}
        - coefficient: 2.414482508398237
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.24463848315638018
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.26088665695000207
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -126.18917640471207
          powers: {beta: 2, elevator: 2}
        - coefficient: 206.33713823450134
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -83.78646155756765
          powers: {alpha: 2, beta: 2, elevator: 2}
      - - coefficient: 0.565180417036256
          powers: {elevator: 1}
        - coefficient: -0.5163353282535649
          powers: {alpha: 1, elevator: 1}
        - coefficient: -5.6096028636481625
          powers: {beta: 2, elevator: 1}
        - coefficient: 8.8705904697013
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.42380114652616
          powers: {elevator: 2}
        - coefficient: 1.1351789333662006
          powers: {alpha: 1, elevator: 2}
        - coefficient: -3.489652150488727
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.11871569300792797
          powers: {beta: 2, elevator: 2}
      - - coefficient: 1.6634090285986671
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.6555895317853957
          powers: {elevator: 1}
        - coefficient: 6.94316250666949
          powers: {elevator: 2}
        - coefficient: -5.699299860906474
          powers: {alpha: 1, elevator: 2}
        - coefficient: 3.2189878867293173
          powers: {beta: 2, elevator: 2}
        - coefficient: -2.984312792586931
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -80.93131825580134
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.029365120390658
          powers: {elevator: 2}
        - coefficient: 4.3407735509827745
          powers: {alpha: 1, elevator: 2}
        - coefficient: -6.289499499355724
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.4136296807157775
          powers: {elevator: 1}
        - coefficient: 0.6231850796071725
          powers: {alpha: 1, elevator: 1}
        - coefficient: 109.26238730257087
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -37.535321645842735
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -136.21879993533526
          powers: {beta: 2, elevator: 2}
        - coefficient: 187.3989811122534
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -64.21933980311186
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: 6.203420572823896
          powers: {elevator: 2}
        - coefficient: -4.526016972722482
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.3547380750031689
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.10692993512000674
          powers: {elevator: 1}
      - - coefficient: 0.05075746378198455
          powers: {elevator: 2}
        - coefficient: 0.21899532542026812
          powers: {beta: 1, elevator: 2}
        - coefficient: -26.406369833219728
          powers: {elevator: 1}
        - coefficient: 36.908737006435715
          powers: {alpha: 1, elevator: 1}
        - coefficient: -13.336382267797415
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.2722791738517847
          powers: {alpha: 3, elevator: 1}
        - coefficient: 538.1668454063155
          powers: {beta: 2, elevator: 2}
        - coefficient: -727.0880140896505
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 245.2686551516418
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: -0.09977133079904311
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.07664477472285683
          powers: {elevator: 1}
        - coefficient: -5.401561367344468
          powers: {beta: 2, elevator: 2}
        - coefficient: 5.77516176744025
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -1.148971945158867
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: 2.8856807046112283
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.1742505927762807
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.023605951598531776
          powers: {beta: 1, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      blend_input_2: elevator
      centers_2: [-0.4363323129985824, -0.2617993877991494, -0.08726646259971647, 0.08726646259971647,
        0.2617993877991494]
      width_2: 0.02617993877991494
      scale: 1.0
    - kind: polynomial
      name: CX_aileron
      terms:
      - coefficient: 8.437980848745712
        powers: {alpha: 6, beta: 2, aileron: 2}
      - coefficient: -605.1959875251019
        powers: {alpha: 4, beta: 4, aileron: 4}
      - coefficient: 0.6273457382807532
        powers: {alpha: 1, aileron: 2}
      - coefficient: 8.892717535466574
        powers: {alpha: 6, aileron: 2}
      - coefficient: -27.46294947507697
        powers: {alpha: 5, aileron: 2}
      - coefficient: -35.91886385649756
        powers: {alpha: 6, aileron: 4}
      - coefficient: 17.6805005892267
        powers: {alpha: 5, beta: 4, aileron: 2}
      - coefficient: -660.4648176029661
        powers: {alpha: 5, beta: 2, aileron: 4}
      - coefficient: -63.20014479849803
        powers: {alpha: 4, aileron: 4}
      - coefficient: -4.93892004757885
        powers: {alpha: 1, aileron: 4}
      - coefficient: 29.300467860683113
        powers: {alpha: 4, aileron: 2}
      - coefficient: -11.531200302990122
        powers: {alpha: 3, aileron: 2}
      - coefficient: -2.457420286706994
        powers: {beta: 4, aileron: 2}
      - coefficient: -28.213868119613505
        powers: {alpha: 1, beta: 2, aileron: 4}
      - coefficient: 220.41388970308017
        powers: {alpha: 6, beta: 2, aileron: 4}
      - coefficient: -307.4992183548306
        powers: {alpha: 6, beta: 4, aileron: 4}
      - coefficient: 23.990181228745115
        powers: {alpha: 1, beta: 4, aileron: 4}
      - coefficient: -0.10240230072042115
        powers: {alpha: 6, beta: 1, aileron: 3}
      - coefficient: 886.2736079975131
        powers: {alpha: 5, beta: 4, aileron: 4}
      - coefficient: 465.1886974646563
        powers: {alpha: 4, beta: 2, aileron: 4}
      - coefficient: 89.4272336091282
        powers: {alpha: 5, aileron: 4}
      - coefficient: 15.674092909909664
        powers: {alpha: 2, aileron: 4}
      - coefficient: 0.03295748878091336
        powers: {alpha: 2, beta: 1, aileron: 1}
      - coefficient: -10.214761098182192
        powers: {alpha: 4, beta: 2, aileron: 2}
      - coefficient: -17.270538185838657
        powers: {alpha: 6, beta: 4, aileron: 2}
      - coefficient: 2.0460975573105666
        powers: {alpha: 1, beta: 2, aileron: 2}
      - coefficient: 17.443084815068428
        powers: {beta: 4, aileron: 4}
      - coefficient: 0.6064064934684048
        powers: {beta: 2, aileron: 2}
      - coefficient: -4.915391162534726
        powers: {beta: 2, aileron: 4}
      - coefficient: -0.03101872011362256
        powers: {alpha: 1, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: polynomial
      name: CX_rudder
      terms:
      - coefficient: 85.29650399440762
        powers: {alpha: 6, beta: 2, rudder: 2}
      - coefficient: -763.1134271126351
        powers: {alpha: 4, beta: 4, rudder: 4}
      - coefficient: 4.91394349346228
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: -0.06793444626087607
        powers: {rudder: 2}
      - coefficient: -13.788168902564774
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 12.45997922840339
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -231.95175124777177
        powers: {alpha: 5, beta: 2, rudder: 2}
      - coefficient: 338.4835853845893
        powers: {alpha: 5, beta: 4, rudder: 4}
      - coefficient: 215.65247459781608
        powers: {alpha: 4, beta: 2, rudder: 2}
      - coefficient: 487.00938695036103
        powers: {alpha: 3, beta: 4, rudder: 4}
      - coefficient: 363.9230341413355
        powers: {alpha: 5, beta: 2, rudder: 4}
      - coefficient: -5.958430090568561
        powers: {alpha: 6, beta: 1, rudder: 3}
      - coefficient: -25.783624789869815
        powers: {alpha: 3, beta: 4, rudder: 2}
      - coefficient: -187.17773260667096
        powers: {alpha: 4, beta: 2, rudder: 4}
      - coefficient: -0.48296830794994616
        powers: {alpha: 2, beta: 3, rudder: 3}
      - coefficient: -3.652107164291564
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: 0.04363036600917812
        powers: {beta: 1, rudder: 1}
      - coefficient: -172.60003291626768
        powers: {alpha: 6, beta: 2, rudder: 4}
      - coefficient: -47.45442668442765
        powers: {alpha: 6, beta: 4, rudder: 2}
      - coefficient: -68.95243741999694
        powers: {alpha: 2, beta: 4, rudder: 4}
      - coefficient: -85.28471703818173
        powers: {alpha: 3, beta: 2, rudder: 2}
      - coefficient: 13.014618900287456
        powers: {alpha: 5, beta: 1, rudder: 3}
      - coefficient: -6.984300517513589
        powers: {alpha: 4, beta: 1, rudder: 3}
      - coefficient: 74.337544276496
        powers: {alpha: 5, beta: 4, rudder: 2}
      - coefficient: 0.6289908672083268
        powers: {alpha: 1, beta: 3, rudder: 3}
      - coefficient: 0.23979019344594707
        powers: {alpha: 1, rudder: 4}
      - coefficient: 0.027219797476054377
        powers: {alpha: 6, rudder: 2}
      - coefficient: -0.18372774274885556
        powers: {alpha: 4, rudder: 4}
      - coefficient: -0.05376749330667828
        powers: {beta: 2, rudder: 2}
      - coefficient: 15.517009291272426
        powers: {alpha: 2, beta: 2, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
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
    - kind: polynomial
      name: CY_aileron
      terms:
      - coefficient: -1396.7739447663075
        powers: {alpha: 6, beta: 1, aileron: 2}
      - coefficient: -16791.899629518364
        powers: {alpha: 6, beta: 3, aileron: 4}
      - coefficient: 12162.954551721852
        powers: {alpha: 6, beta: 1, aileron: 4}
      - coefficient: 1969.4706178049737
        powers: {alpha: 6, beta: 3, aileron: 2}
      - coefficient: -23.299088195215795
        powers: {beta: 3, aileron: 4}
      - coefficient: -41.51130405689735
        powers: {alpha: 1, beta: 1, aileron: 2}
      - coefficient: -852.3206754068691
        powers: {alpha: 1, beta: 3, aileron: 4}
      - coefficient: 4.5838292721846585
        powers: {beta: 3, aileron: 2}
      - coefficient: 366.3526572561144
        powers: {alpha: 1, beta: 1, aileron: 4}
      - coefficient: 2202.5672332216545
        powers: {alpha: 2, beta: 1, aileron: 4}
      - coefficient: 4932.238373205776
        powers: {alpha: 5, beta: 1, aileron: 2}
      - coefficient: -5747.867659532476
        powers: {alpha: 4, beta: 1, aileron: 2}
      - coefficient: -42891.343194423345
        powers: {alpha: 5, beta: 1, aileron: 4}
      - coefficient: -22095.585332876813
        powers: {alpha: 3, beta: 1, aileron: 4}
      - coefficient: -239.98523039107903
        powers: {alpha: 2, beta: 1, aileron: 2}
      - coefficient: 50254.63839609654
        powers: {alpha: 4, beta: 1, aileron: 4}
      - coefficient: 2496.2421390165455
        powers: {alpha: 3, beta: 1, aileron: 2}
      - coefficient: -6682.312798012898
        powers: {alpha: 5, beta: 3, aileron: 2}
      - coefficient: 7268.2783184410355
        powers: {alpha: 4, beta: 3, aileron: 2}
      - coefficient: 56752.70407290963
        powers: {alpha: 5, beta: 3, aileron: 4}
      - coefficient: 22971.996349508103
        powers: {alpha: 3, beta: 3, aileron: 4}
      - coefficient: 95.92095918536072
        powers: {alpha: 1, beta: 3, aileron: 2}
      - coefficient: -62030.843358549355
        powers: {alpha: 4, beta: 3, aileron: 4}
      - coefficient: -2661.1887773192348
        powers: {alpha: 3, beta: 3, aileron: 2}
      - coefficient: -0.2094198054344326
        powers: {alpha: 6, beta: 2, aileron: 3}
      - coefficient: 0.01613319563738091
        powers: {alpha: 1, aileron: 1}
      - coefficient: -0.02195374152305014
        powers: {aileron: 1}
      - coefficient: -12.276555291281753
        powers: {beta: 1, aileron: 4}
      - coefficient: 1.0060716963338607
        powers: {beta: 1, aileron: 2}
      - coefficient: 0.023879779533163264
        powers: {alpha: 6, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: polynomial
      name: CY_rudder
      terms:
      - coefficient: -104.01191387379008
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 9.520944863987166
        powers: {alpha: 6, rudder: 1}
      - coefficient: -39.90937395311212
        powers: {alpha: 2, beta: 1, rudder: 4}
      - coefficient: 94.38589500442745
        powers: {alpha: 5, rudder: 3}
      - coefficient: -9.565959140779798
        powers: {alpha: 3, rudder: 1}
      - coefficient: -28.092341707984705
        powers: {alpha: 5, rudder: 1}
      - coefficient: 45.746368339868106
        powers: {alpha: 6, beta: 2, rudder: 3}
      - coefficient: 296.5679376131615
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 160.0462533087356
        powers: {alpha: 6, beta: 1, rudder: 4}
      - coefficient: -34.695773721624015
        powers: {alpha: 6, rudder: 3}
      - coefficient: 0.2519786067156951
        powers: {rudder: 1}
      - coefficient: -108.99855339245329
        powers: {alpha: 5, beta: 2, rudder: 3}
      - coefficient: -399.07834931436486
        powers: {alpha: 5, beta: 1, rudder: 4}
      - coefficient: -271.064835058418
        powers: {alpha: 4, beta: 1, rudder: 2}
      - coefficient: 266.71993102411415
        powers: {alpha: 4, beta: 1, rudder: 4}
      - coefficient: 64.70914369748155
        powers: {alpha: 4, beta: 2, rudder: 3}
      - coefficient: -261.58278491830805
        powers: {alpha: 3, beta: 3, rudder: 4}
      - coefficient: 81.67612891819181
        powers: {alpha: 3, beta: 1, rudder: 2}
      - coefficient: -1.3489201930493293
        powers: {beta: 2, rudder: 3}
      - coefficient: -5.430567521171414
        powers: {alpha: 4, beta: 3, rudder: 2}
      - coefficient: 934.1572102023439
        powers: {alpha: 4, beta: 3, rudder: 4}
      - coefficient: 0.8406906582562889
        powers: {beta: 3, rudder: 2}
      - coefficient: 27.730044793664593
        powers: {alpha: 4, rudder: 1}
      - coefficient: 20.884074556593003
        powers: {alpha: 3, rudder: 3}
      - coefficient: 0.15406554786174476
        powers: {alpha: 1, rudder: 1}
      - coefficient: 337.7903163288287
        powers: {alpha: 6, beta: 3, rudder: 4}
      - coefficient: -990.6264163069408
        powers: {alpha: 5, beta: 3, rudder: 4}
      - coefficient: 0.12249605002452646
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -0.4314684282066055
        powers: {alpha: 2, beta: 4, rudder: 1}
      - coefficient: -80.43313216324646
        powers: {alpha: 4, rudder: 3}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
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
      name: CZ_elevator
      blend_input: alpha
      centers: [-0.08726646259971647, 0.08726646259971647, 0.22689280275926285, 0.3665191429188092, 0.5235987755982988,
        0.6632251157578453, 0.8028514559173916, 0.9424777960769379, 1.0821041362364843, 1.2566370614359172,
        1.4835298641951802]
      width: 0.07853981633974483
      pieces:
      - - coefficient: -0.5505885532992892
          powers: {elevator: 1}
        - coefficient: 1.0300284107716966
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.42117829530447587
          powers: {elevator: 2}
        - coefficient: 0.6728399817670756
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.18917777420986795
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.250805739078537
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.24106673877313822
          powers: {alpha: 1, beta: 1, elevator: 2}
      - - coefficient: -0.45282351150601463
          powers: {elevator: 1}
        - coefficient: 0.29097152011145994
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.11308403143726861
          powers: {elevator: 2}
        - coefficient: 0.2594535790327959
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.4875352230294373
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.5723535622398419
          powers: {beta: 1, elevator: 2}
      - - coefficient: -0.45703068441105626
          powers: {elevator: 1}
        - coefficient: 0.2963880055731577
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.06056136442376
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.3239826480047746
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.09563132669389955
          powers: {elevator: 2}
        - coefficient: -20.113077737880356
          powers: {alpha: 1, beta: 1, elevator: 2}
        - coefficient: -173.33987466019448
          powers: {alpha: 2, beta: 1, elevator: 2}
        - coefficient: -453.77243036412364
          powers: {alpha: 3, beta: 1, elevator: 2}
      - - coefficient: -0.4763882420000806
          powers: {elevator: 1}
        - coefficient: 0.1795397176371943
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.0689395020011032
          powers: {beta: 1, elevator: 2}
      - - coefficient: -0.47686975625481276
          powers: {elevator: 1}
        - coefficient: 0.3766652493799412
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.24424998722866625
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.23231572491819916
          powers: {elevator: 2}
        - coefficient: 3.0487957060206763
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.43276289791578154
          powers: {beta: 1, elevator: 2}
        - coefficient: -1.1960583932796858
          powers: {alpha: 1, beta: 1, elevator: 2}
      - - coefficient: -0.5904974816798556
          powers: {elevator: 1}
        - coefficient: -0.5199306117861835
          powers: {elevator: 2}
        - coefficient: 0.44805720528848225
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.02064863685060641
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.6296501571418307
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.19278256502970437
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -0.5262090424049095
          powers: {elevator: 1}
        - coefficient: 0.2637524142113962
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.29342740211234986
          powers: {elevator: 2}
        - coefficient: 0.10725345093780138
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.2859705979056418
          powers: {beta: 2, elevator: 2}
        - coefficient: 1.9387743356419
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -25.393600151542206
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.47279137879798055
          powers: {elevator: 1}
        - coefficient: 0.3975136362454605
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.6263691982250992
          powers: {beta: 1, elevator: 2}
        - coefficient: 0.34993355645284846
          powers: {elevator: 2}
        - coefficient: -5.2012527068055405
          powers: {alpha: 1, elevator: 2}
        - coefficient: 23.962994707413813
          powers: {alpha: 2, elevator: 2}
        - coefficient: -4.668747146794521
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 29.556169682781917
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -374.66206397759305
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.456781926641242
          powers: {elevator: 1}
        - coefficient: 0.542424783492905
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.0925371034458538
          powers: {beta: 1, elevator: 2}
        - coefficient: 0.08379053552654875
          powers: {elevator: 2}
        - coefficient: -4.628251352116003
          powers: {alpha: 1, elevator: 2}
        - coefficient: 44.29923291302232
          powers: {alpha: 2, elevator: 2}
        - coefficient: -138.7418483761281
          powers: {alpha: 3, elevator: 2}
      - - coefficient: -0.45392020687831974
          powers: {elevator: 1}
        - coefficient: 0.4052438469102322
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.2552744859412883
          powers: {elevator: 2}
        - coefficient: 3.295163925051133
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.03137130099398632
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.0068229805700295056
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: -0.9432398141333609
          powers: {elevator: 1}
        - coefficient: 1.0825466927941112
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.9865784655104289
          powers: {elevator: 2}
        - coefficient: 1.3189546435619057
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.5980162505829268
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.4921297122225814
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.5518103405794585
          powers: {elevator: 1}
        - coefficient: 1.3946338968389294
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.6844516743958107
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.054051301252865114
          powers: {elevator: 2}
        - coefficient: 1.2910884933687217
          powers: {beta: 2, elevator: 2}
        - coefficient: -1.7527275416358643
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.5253134719890027
          powers: {elevator: 1}
        - coefficient: 2.859644297359892
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.31020930680655684
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.9569029770138551
          powers: {beta: 1, elevator: 2}
        - coefficient: -6.24184320594922
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.6823127156135466
          powers: {elevator: 1}
        - coefficient: 0.10745251771830053
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.4858021927987268
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.6737082102370345
          powers: {elevator: 1}
        - coefficient: 0.7861117573426127
          powers: {beta: 2, elevator: 2}
        - coefficient: 1.1227778959150587
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -1.1876200311601686
          powers: {elevator: 1}
        - coefficient: 0.47639413536975356
          powers: {beta: 2, elevator: 2}
        - coefficient: 1.9338020892678935
          powers: {alpha: 1, elevator: 1}
        - coefficient: 11.138081161700113
          powers: {elevator: 2}
        - coefficient: 0.5323735363898232
          powers: {beta: 2, elevator: 1}
        - coefficient: -87.31691858031023
          powers: {alpha: 1, elevator: 2}
        - coefficient: 222.09149275874086
          powers: {alpha: 2, elevator: 2}
        - coefficient: -191.386178374277
          powers: {alpha: 3, elevator: 2}
      - - coefficient: -2.40304095399645
          powers: {elevator: 1}
        - coefficient: 1.0870126738294508
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.704256535106454
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.2591091621501667
          powers: {elevator: 2}
        - coefficient: 2.0771060676830677
          powers: {beta: 2, elevator: 2}
        - coefficient: -15.307126795148429
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.4769211079295683
          powers: {elevator: 1}
        - coefficient: 0.8316459635353513
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.13300376751600526
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -1.1119230589914217
          powers: {elevator: 1}
        - coefficient: 1.9606113969960302
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.123872438021525
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.5722953437316615
          powers: {elevator: 1}
        - coefficient: 0.5947348619611044
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.9634948104983343
          powers: {beta: 2, elevator: 2}
      - - coefficient: -5.013127228819854
          powers: {elevator: 1}
        - coefficient: 0.7603711290294587
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.3553319308024672
          powers: {elevator: 2}
        - coefficient: -4.302720214888953
          powers: {beta: 2, elevator: 1}
        - coefficient: 17.088185725038667
          powers: {alpha: 1, elevator: 1}
        - coefficient: -16.447909342272705
          powers: {alpha: 2, elevator: 1}
        - coefficient: 27.236415580216153
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -48.81101166378002
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 26.971812539444407
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 3.293424754186866
          powers: {elevator: 1}
        - coefficient: 0.7520667234882668
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.31194706722866494
          powers: {elevator: 2}
        - coefficient: 1.3417778748350655
          powers: {beta: 2, elevator: 2}
        - coefficient: -12.722656630112098
          powers: {alpha: 1, elevator: 1}
        - coefficient: 11.086230931601959
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 3.7751360034112853
          powers: {elevator: 1}
        - coefficient: 0.7006794619884622
          powers: {beta: 2, elevator: 1}
        - coefficient: -24.565116388936783
          powers: {alpha: 1, elevator: 1}
        - coefficient: 50.083501504294375
          powers: {alpha: 2, elevator: 1}
        - coefficient: -35.393844660072396
          powers: {alpha: 3, elevator: 1}
        - coefficient: -6.455525431132036
          powers: {elevator: 2}
        - coefficient: 49.70777053882256
          powers: {alpha: 1, elevator: 2}
        - coefficient: -118.47030135802244
          powers: {alpha: 2, elevator: 2}
        - coefficient: 90.1090701790727
          powers: {alpha: 3, elevator: 2}
        - coefficient: -0.26471958022484343
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -1.0529255529299284
          powers: {elevator: 1}
        - coefficient: 1.4257306033351007
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.45891624755127375
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.07315850568644956
          powers: {elevator: 2}
        - coefficient: 1.9819660050848347
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.14949341196594776
          powers: {beta: 2, elevator: 2}
      - - coefficient: -0.7623973790631152
          powers: {elevator: 1}
        - coefficient: 0.7606584263210991
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.7207537444152506
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.34889888765219
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.228287638520277
          powers: {elevator: 2}
        - coefficient: -2.1054335421684085
          powers: {alpha: 1, elevator: 2}
      - - coefficient: 2.721603829150241
          powers: {elevator: 1}
        - coefficient: 0.5505565072185415
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.18360321375327765
          powers: {elevator: 2}
        - coefficient: -7.800692818476
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.922280108408588
          powers: {alpha: 2, elevator: 1}
        - coefficient: -24.12935444602995
          powers: {beta: 2, elevator: 2}
        - coefficient: 71.09259400921475
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -52.11665121673175
          powers: {alpha: 2, beta: 2, elevator: 2}
      - - coefficient: -0.38804050510078036
          powers: {elevator: 1}
        - coefficient: 0.41298837055291054
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.0341221218137194
          powers: {elevator: 2}
      - - coefficient: 1.2549687556458577
          powers: {elevator: 1}
        - coefficient: 0.4059552345200069
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.1239903183748459
          powers: {elevator: 2}
        - coefficient: -2.408161459628367
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.8338825957565494
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.4244876006898612
          powers: {beta: 2, elevator: 2}
      - - coefficient: 1.722880011617233
          powers: {elevator: 1}
        - coefficient: -6.2020198724986715
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.5665880661407727
          powers: {elevator: 2}
        - coefficient: 5.367588441479805
          powers: {alpha: 2, elevator: 1}
        - coefficient: -16.27594227875938
          powers: {beta: 2, elevator: 1}
        - coefficient: 45.6610338098006
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -32.255650675050276
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 3.226874843127619
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -0.44114580602941345
          powers: {elevator: 2}
        - coefficient: 12.409753285616766
          powers: {elevator: 1}
        - coefficient: -42.08140156657062
          powers: {alpha: 1, elevator: 1}
        - coefficient: 36.48626831791253
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.6306598767652414
          powers: {beta: 2, elevator: 2}
        - coefficient: 4.891986092346442
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -15.773051860359024
          powers: {beta: 2, elevator: 1}
        - coefficient: 46.59634081299989
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -35.15142594282093
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.9822109583980514
          powers: {elevator: 1}
        - coefficient: 0.5243955222288063
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.9559702128639076
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.3976773039327977
          powers: {elevator: 2}
        - coefficient: 1.899683125290335
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.6488764416938075
          powers: {beta: 2, elevator: 2}
      - - coefficient: -1.0270712006594853
          powers: {elevator: 1}
        - coefficient: 0.3910644365646407
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.831195816114706
          powers: {elevator: 2}
        - coefficient: 4.5708385124353414
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.6206350749571816
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.29053020830766363
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2903124011279332
          powers: {beta: 2, elevator: 2}
      - - coefficient: 5.440651794718313
          powers: {elevator: 1}
        - coefficient: 0.4311811817586353
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.35102456068369503
          powers: {elevator: 2}
        - coefficient: 0.0935657785461692
          powers: {beta: 2, elevator: 2}
        - coefficient: -13.119469862059011
          powers: {alpha: 1, elevator: 1}
        - coefficient: 7.47746462196941
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -45.505436005943686
          powers: {elevator: 2}
        - coefficient: 96.13930264288003
          powers: {alpha: 1, elevator: 2}
        - coefficient: -27.41073663950263
          powers: {alpha: 2, elevator: 2}
        - coefficient: -27.509619414160888
          powers: {alpha: 3, elevator: 2}
        - coefficient: -0.028664720647156586
          powers: {elevator: 1}
        - coefficient: -1.9189824075283146
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.72063003861982
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.05424890398970637
          powers: {beta: 2, elevator: 2}
      - - coefficient: -34.32362143021939
          powers: {elevator: 1}
        - coefficient: 58.36979974344817
          powers: {alpha: 1, elevator: 1}
        - coefficient: 9.752224192283926
          powers: {alpha: 2, elevator: 1}
        - coefficient: -37.54925958321235
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.30721323005842527
          powers: {elevator: 2}
        - coefficient: 0.15324327292866777
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.37371945127376954
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.0207413695374752
          powers: {beta: 2, elevator: 2}
      - - coefficient: -0.30037286861750284
          powers: {elevator: 1}
        - coefficient: -3.823343152606691
          powers: {beta: 2, elevator: 1}
        - coefficient: -9.199217286931594
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.04132829818343106
          powers: {elevator: 2}
        - coefficient: 5.089253655882442
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 11.246994251470177
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: -2.115506525179169
          powers: {elevator: 1}
        - coefficient: -8.825838938238324
          powers: {elevator: 2}
        - coefficient: 8.507615317125696
          powers: {alpha: 1, elevator: 2}
        - coefficient: -4.47771016573115
          powers: {beta: 2, elevator: 1}
        - coefficient: 5.579165985155391
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.6621021306095893
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.37885507669971175
          powers: {elevator: 1}
        - coefficient: 0.21991169403355185
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.197137430056581
          powers: {elevator: 2}
        - coefficient: 4.831520498989418
          powers: {alpha: 1, elevator: 2}
        - coefficient: -5.535481794046229
          powers: {beta: 2, elevator: 2}
        - coefficient: 6.395995165685608
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: 1.632781842324463
          powers: {beta: 2, elevator: 2}
        - coefficient: 3.8716305640158923
          powers: {elevator: 2}
        - coefficient: -3.6361527116930827
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.02114318359539903
          powers: {elevator: 1}
        - coefficient: -2.684234847909492
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.194647430869267
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -1.0547339388972452
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.1656261940946067
          powers: {beta: 2, elevator: 2}
        - coefficient: 6.5875985764184355
          powers: {elevator: 1}
        - coefficient: -6.668019143291879
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.9363392586466406
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 77.54685209929455
          powers: {elevator: 1}
        - coefficient: 1.3146609615914555
          powers: {beta: 2, elevator: 1}
        - coefficient: -238.19359065308373
          powers: {alpha: 1, elevator: 1}
        - coefficient: 243.93260024365478
          powers: {alpha: 2, elevator: 1}
        - coefficient: -83.54460194214799
          powers: {alpha: 3, elevator: 1}
        - coefficient: 152.28363865122077
          powers: {elevator: 2}
        - coefficient: -462.7847450719414
          powers: {alpha: 1, elevator: 2}
        - coefficient: 471.37753929431744
          powers: {alpha: 2, elevator: 2}
        - coefficient: -160.84294612553597
          powers: {alpha: 3, elevator: 2}
        - coefficient: 2.1397818135067217
          powers: {beta: 2, elevator: 2}
      - - coefficient: 19.681095799477276
          powers: {elevator: 1}
        - coefficient: -82.89152603629054
          powers: {beta: 2, elevator: 1}
        - coefficient: -63.7846143497614
          powers: {alpha: 1, elevator: 1}
        - coefficient: 67.74420025836994
          powers: {alpha: 2, elevator: 1}
        - coefficient: -24.243934638703912
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.3184103484826275
          powers: {elevator: 2}
        - coefficient: 179.5996962823231
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -124.3380062129603
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 27.291169342451603
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -26.296798038319356
          powers: {elevator: 2}
        - coefficient: 43.324216326552985
          powers: {alpha: 1, elevator: 2}
        - coefficient: -17.79151831957304
          powers: {alpha: 2, elevator: 2}
        - coefficient: -0.4194091674822519
          powers: {elevator: 1}
        - coefficient: -10.620866401301528
          powers: {beta: 2, elevator: 2}
        - coefficient: 13.253115155696033
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 0.7821410818060358
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.14082145127514498
          powers: {elevator: 2}
        - coefficient: 0.4430980903505773
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.04204946261216626
          powers: {elevator: 1}
        - coefficient: 0.30088289145592084
          powers: {beta: 2, elevator: 1}
        - coefficient: -254.91234763014398
          powers: {beta: 2, elevator: 2}
        - coefficient: 732.1954622846436
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -724.4031579670072
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: 245.93668273443382
          powers: {alpha: 3, beta: 2, elevator: 2}
        - coefficient: -0.644584479536743
          powers: {beta: 1, elevator: 2}
      - - coefficient: 0.7613690704489614
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.0553351734543557
          powers: {elevator: 1}
        - coefficient: 16.824189813037034
          powers: {alpha: 1, elevator: 1}
        - coefficient: -34.06825407191424
          powers: {alpha: 2, elevator: 1}
        - coefficient: 15.642484655691002
          powers: {alpha: 3, elevator: 1}
        - coefficient: -13.638961342741457
          powers: {beta: 2, elevator: 2}
        - coefficient: 10.717695490811668
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: 10.53951764451426
          powers: {elevator: 1}
        - coefficient: 21.119010693953708
          powers: {elevator: 2}
        - coefficient: -9.431838164577616
          powers: {alpha: 1, elevator: 1}
        - coefficient: 5.1838938739221705
          powers: {beta: 2, elevator: 1}
        - coefficient: -18.545398924421406
          powers: {alpha: 1, elevator: 2}
        - coefficient: 10.327276634986728
          powers: {beta: 2, elevator: 2}
      - - coefficient: 22.015291319790524
          powers: {elevator: 1}
        - coefficient: -32.232439642027444
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.0093448568364474
          powers: {beta: 2, elevator: 1}
        - coefficient: 8.425224998388247
          powers: {beta: 2, elevator: 2}
        - coefficient: -13.701129266922559
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 1.147255656995529
          powers: {elevator: 2}
        - coefficient: 11.57206230793315
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 8.836918651039115
          powers: {elevator: 2}
        - coefficient: -14.487127863009277
          powers: {alpha: 1, elevator: 2}
        - coefficient: -35.010290145485556
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.47003321044194063
          powers: {elevator: 1}
        - coefficient: 25.622013726133535
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 6.068298901875858
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -1.119243705814184
          powers: {beta: 1, elevator: 2}
        - coefficient: -45.99244509335136
          powers: {beta: 2, elevator: 2}
        - coefficient: 36.184469883112
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -3.675709433242095
          powers: {elevator: 2}
        - coefficient: 0.05792547932741523
          powers: {elevator: 1}
        - coefficient: 0.6991447529628265
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.895325908673164
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -9.591717258603795
          powers: {beta: 2, elevator: 1}
        - coefficient: 13.892903685610012
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.021053617742342663
          powers: {elevator: 1}
        - coefficient: -4.196468629915806
          powers: {elevator: 2}
        - coefficient: 3.3591697641387097
          powers: {alpha: 1, elevator: 2}
        - coefficient: -1.5345026321355386
          powers: {beta: 2, elevator: 2}
        - coefficient: -4.413677993556014
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 12.384008432855028
          powers: {elevator: 1}
        - coefficient: 24.446361123015166
          powers: {elevator: 2}
        - coefficient: 9.920523457277621
          powers: {beta: 2, elevator: 1}
        - coefficient: 20.317381001753404
          powers: {beta: 2, elevator: 2}
        - coefficient: -11.088905239789298
          powers: {alpha: 1, elevator: 1}
        - coefficient: -21.61226697897542
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -0.7741968154569975
          powers: {elevator: 1}
        - coefficient: -2.842584393746669
          powers: {beta: 2, elevator: 1}
        - coefficient: 141.66842954973188
          powers: {elevator: 2}
        - coefficient: -211.21836172814378
          powers: {alpha: 1, elevator: 2}
        - coefficient: 87.01709995426167
          powers: {alpha: 2, elevator: 2}
        - coefficient: -4.488582935039207
          powers: {alpha: 3, elevator: 2}
        - coefficient: 12.711795886961331
          powers: {beta: 2, elevator: 2}
        - coefficient: -21.590699323868233
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 0.5680947362172236
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 3.149247554163175
          powers: {elevator: 2}
        - coefficient: -27.868264194286645
          powers: {beta: 2, elevator: 2}
        - coefficient: 22.365104475652227
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -2.8534915993654186
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.76756973485868
          powers: {elevator: 1}
        - coefficient: 0.3994105456683332
          powers: {beta: 2, elevator: 1}
      - - coefficient: -55.33120330596085
          powers: {beta: 2, elevator: 2}
        - coefficient: -0.5869106034973816
          powers: {elevator: 2}
        - coefficient: -1.1808765172792188
          powers: {beta: 1, elevator: 2}
        - coefficient: 39.48499819512819
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 0.1323094194723416
          powers: {elevator: 1}
        - coefficient: 1.5735753501755
          powers: {beta: 2, elevator: 1}
      - - coefficient: 1.9408677251151565
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.7940875538668482
          powers: {elevator: 1}
        - coefficient: -16.01716266965731
          powers: {beta: 2, elevator: 2}
        - coefficient: 9.098941062591418
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 0.651169505696296
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.27006837482290774
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.6803629302199645
          powers: {beta: 1, elevator: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      blend_input_2: elevator
      centers_2: [-0.4363323129985824, -0.2617993877991494, -0.08726646259971647, 0.08726646259971647,
        0.2617993877991494]
      width_2: 0.02617993877991494
      scale: 1.0
    - kind: blended
      name: CZ_aileron
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.19321534960016984
          powers: {aileron: 1, beta: 1}
      - - coefficient: -0.0846946632225774
          powers: {aileron: 2}
      - - coefficient: -0.3789550510333749
          powers: {aileron: 2}
      - - coefficient: -0.24317476898756846
          powers: {aileron: 2}
      - - coefficient: -1.7747357071629988
          powers: {aileron: 2, beta: 2}
      - - coefficient: -1.8830247848412398
          powers: {aileron: 2}
        - coefficient: 3.4823170096876908
          powers: {aileron: 2, alpha: 1}
      - - coefficient: 0.3916520062485014
          powers: {aileron: 2}
      - - coefficient: 0.7348064179196812
          powers: {aileron: 2}
      - - coefficient: 0.6795429585596908
          powers: {aileron: 2}
        - coefficient: -68.59848520968528
          powers: {aileron: 4, beta: 2}
        - coefficient: -800.2624429742083
          powers: {aileron: 4, beta: 4}
        - coefficient: 825.2446496829484
          powers: {aileron: 4, alpha: 1, beta: 4}
        - coefficient: 41.42528539492466
          powers: {aileron: 2, beta: 2}
        - coefficient: -47.48513488395787
          powers: {aileron: 2, alpha: 1, beta: 2}
        - coefficient: 10.164271923694466
          powers: {aileron: 2, alpha: 2, beta: 2}
      - - coefficient: 260.21354907214055
          powers: {aileron: 4, beta: 4}
        - coefficient: -12.31267095598232
          powers: {aileron: 2, beta: 2}
        - coefficient: 21.886882502741244
          powers: {aileron: 2}
        - coefficient: -15.449481828959858
          powers: {aileron: 2, alpha: 1}
        - coefficient: -633.624416376511
          powers: {aileron: 4}
        - coefficient: 809.7928380408956
          powers: {aileron: 4, alpha: 1}
        - coefficient: -255.1431652144578
          powers: {aileron: 4, alpha: 2}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: polynomial
      name: CZ_rudder
      terms:
      - coefficient: 0.3797160810415536
        powers: {alpha: 6, rudder: 2}
      - coefficient: -1.7701124079530643
        powers: {alpha: 5, rudder: 4}
      - coefficient: 0.024561539628458973
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 0.476069780368865
        powers: {alpha: 1, rudder: 4}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        rudder: [-0.5235987755982988, 0.5235987755982988]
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
    - kind: polynomial
      name: Cl_aileron
      terms:
      - coefficient: -21.92374526222728
        powers: {alpha: 6, beta: 1, aileron: 2}
      - coefficient: 284.47410795668003
        powers: {alpha: 6, beta: 1, aileron: 4}
      - coefficient: 32.1321946836569
        powers: {alpha: 5, beta: 3, aileron: 2}
      - coefficient: -0.06605675767947557
        powers: {aileron: 1}
      - coefficient: 381.0491292758445
        powers: {alpha: 5, beta: 3, aileron: 4}
      - coefficient: 0.052499142102466784
        powers: {alpha: 1, aileron: 1}
      - coefficient: -0.3226078156158666
        powers: {alpha: 4, aileron: 3}
      - coefficient: 0.5079002246928948
        powers: {beta: 2, aileron: 3}
      - coefficient: 22.556273961297496
        powers: {alpha: 3, beta: 1, aileron: 2}
      - coefficient: -55.49556485275476
        powers: {alpha: 4, beta: 3, aileron: 2}
      - coefficient: 22.608317220946248
        powers: {alpha: 2, beta: 1, aileron: 4}
      - coefficient: -262.2432999225069
        powers: {alpha: 4, beta: 3, aileron: 4}
      - coefficient: -1.2320287680722448
        powers: {beta: 3, aileron: 2}
      - coefficient: 78.22772474758841
        powers: {alpha: 5, beta: 1, aileron: 2}
      - coefficient: -9.11499552602475
        powers: {alpha: 6, beta: 3, aileron: 2}
      - coefficient: -121.79552497562756
        powers: {alpha: 6, beta: 3, aileron: 4}
      - coefficient: -381.92885982392045
        powers: {alpha: 3, beta: 1, aileron: 4}
      - coefficient: 6.1152366836001155
        powers: {beta: 3, aileron: 4}
      - coefficient: -0.17031374942555086
        powers: {alpha: 3, beta: 2, aileron: 1}
      - coefficient: 0.5505878968400075
        powers: {alpha: 5, aileron: 3}
      - coefficient: 0.1864668437791308
        powers: {alpha: 1, beta: 2, aileron: 1}
      - coefficient: -0.267457182354673
        powers: {alpha: 6, aileron: 3}
      - coefficient: -0.9093303342674419
        powers: {alpha: 1, beta: 2, aileron: 3}
      - coefficient: -78.96474902127973
        powers: {alpha: 4, beta: 1, aileron: 2}
      - coefficient: 0.13490398536365408
        powers: {beta: 1, aileron: 2}
      - coefficient: 0.6554853990009021
        powers: {alpha: 5, beta: 2, aileron: 3}
      - coefficient: -0.46105331719871956
        powers: {beta: 4, aileron: 3}
      - coefficient: -997.6409891623985
        powers: {alpha: 5, beta: 1, aileron: 4}
      - coefficient: 1072.0844949488303
        powers: {alpha: 4, beta: 1, aileron: 4}
      - coefficient: 33.34409808737884
        powers: {alpha: 3, beta: 3, aileron: 2}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder
      terms:
      - coefficient: 1.8882892301059224
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 7.0229866946156125
        powers: {alpha: 5, beta: 4, rudder: 3}
      - coefficient: 1.064215982151317
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: -2.386343552390916
        powers: {alpha: 6, beta: 3, rudder: 2}
      - coefficient: 0.024344098797176254
        powers: {rudder: 1}
      - coefficient: -0.08140373131411993
        powers: {alpha: 2, rudder: 1}
      - coefficient: 6.062357828338761
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: -3.3838494197123645
        powers: {alpha: 6, beta: 2, rudder: 3}
      - coefficient: -19.787324846749467
        powers: {alpha: 3, beta: 4, rudder: 3}
      - coefficient: -2.486503403508434
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 0.25707695939626557
        powers: {beta: 4, rudder: 3}
      - coefficient: -1.198740733978003
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 2.673149645877516
        powers: {alpha: 5, beta: 3, rudder: 2}
      - coefficient: -0.14456064423414863
        powers: {alpha: 6, rudder: 1}
      - coefficient: 0.6195958225661334
        powers: {alpha: 6, rudder: 3}
      - coefficient: -4.096022282490979
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: 6.192931902457665
        powers: {alpha: 4, beta: 2, rudder: 3}
      - coefficient: 0.21662963391604417
        powers: {alpha: 5, rudder: 1}
      - coefficient: -0.989422149678218
        powers: {alpha: 5, rudder: 3}
      - coefficient: -1.6774080785427288
        powers: {alpha: 1, beta: 2, rudder: 3}
      - coefficient: 3.344056376956238
        powers: {alpha: 6, beta: 3, rudder: 4}
      - coefficient: -1.635914923353677
        powers: {alpha: 6, beta: 1, rudder: 4}
      - coefficient: -0.07161974923997398
        powers: {beta: 2, rudder: 1}
      - coefficient: 0.44187938732145565
        powers: {alpha: 1, beta: 2, rudder: 1}
      - coefficient: 0.31265037778755983
        powers: {alpha: 3, rudder: 3}
      - coefficient: -1.637674824357377
        powers: {alpha: 2, beta: 4, rudder: 1}
      - coefficient: 10.854424818457439
        powers: {alpha: 2, beta: 4, rudder: 3}
      - coefficient: -7.669559953703168
        powers: {alpha: 3, beta: 3, rudder: 4}
      - coefficient: 3.2791045410497413
        powers: {alpha: 2, beta: 3, rudder: 4}
      - coefficient: 2.0827055603386206
        powers: {alpha: 4, beta: 1, rudder: 4}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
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
      name: Cm_elevator
      blend_input: alpha
      centers: [-0.08726646259971647, 0.08726646259971647, 0.22689280275926285, 0.3665191429188092, 0.5235987755982988,
        0.6632251157578453, 0.8028514559173916, 0.9424777960769379, 1.0821041362364843, 1.2566370614359172,
        1.4835298641951802]
      width: 0.07853981633974483
      pieces:
      - - coefficient: -2.0457383833783407
          powers: {elevator: 1}
        - coefficient: -1.3771135360981512
          powers: {elevator: 2}
        - coefficient: 0.655747650815434
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.15123636657535877
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.1883935674718337
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.9896715910047394
          powers: {beta: 2, elevator: 2}
      - - coefficient: -2.315064116995563
          powers: {elevator: 1}
        - coefficient: -1.5129765098415238
          powers: {elevator: 2}
        - coefficient: 0.47250518789770496
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.5439388907834326
          powers: {beta: 1, elevator: 1}
        - coefficient: -1.7428681980372247
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.0035607346805848
          powers: {beta: 1, elevator: 2}
      - - coefficient: -1.8490110927446073
          powers: {elevator: 1}
        - coefficient: 0.404516208463221
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.3915561053667287
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.30690881383215246
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.3219266764970928
          powers: {elevator: 2}
        - coefficient: -0.6329306992884532
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -1.8809030993922233
          powers: {elevator: 1}
        - coefficient: 2.3259254765079262
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.08666946988358373
          powers: {beta: 2, elevator: 2}
        - coefficient: -2.7507098026456243
          powers: {beta: 1, elevator: 2}
        - coefficient: -0.10303520709446215
          powers: {elevator: 2}
        - coefficient: -1.1274806475492478
          powers: {alpha: 1, elevator: 2}
        - coefficient: -7.134233309480279
          powers: {alpha: 1, beta: 1, elevator: 2}
        - coefficient: -39.12740191038353
          powers: {alpha: 2, beta: 1, elevator: 2}
      - - coefficient: -1.936346931830392
          powers: {elevator: 1}
        - coefficient: 2.788865370007708
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.5412254333154158
          powers: {beta: 1, elevator: 1}
        - coefficient: 3.4593060488099994
          powers: {elevator: 2}
        - coefficient: 40.107545611463394
          powers: {alpha: 1, elevator: 2}
        - coefficient: 151.40185323085745
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.8610175612588908
          powers: {beta: 1, elevator: 2}
        - coefficient: -2.9420210008509673
          powers: {alpha: 1, beta: 1, elevator: 2}
        - coefficient: -2.9616592384449922
          powers: {beta: 2, elevator: 2}
      - - coefficient: -2.5292919293983904
          powers: {elevator: 1}
        - coefficient: -2.3105333209355132
          powers: {elevator: 2}
        - coefficient: 2.8474771420047036
          powers: {beta: 2, elevator: 2}
        - coefficient: 1.6336428206387519
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.16377400498193315
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 44.79545051961817
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 74.74070988659913
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.39429939734256486
          powers: {alpha: 1, elevator: 1}
        - coefficient: -15.63804792636509
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.739301329261499
          powers: {elevator: 1}
        - coefficient: -0.9112225622984328
          powers: {elevator: 2}
        - coefficient: 0.29356279517969663
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.2662669607633945
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.1743566933243096
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.3433596524446325
          powers: {alpha: 1, elevator: 1}
        - coefficient: 32.56271026123829
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.9227294933738297
          powers: {elevator: 1}
        - coefficient: 0.37200141581328827
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.9526712826644115
          powers: {beta: 1, elevator: 2}
        - coefficient: 0.45426267209318355
          powers: {elevator: 2}
        - coefficient: -6.6297631320201695
          powers: {alpha: 1, elevator: 2}
        - coefficient: 44.91876402025065
          powers: {alpha: 2, elevator: 2}
        - coefficient: 0.5931993191815841
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.23063979517104
          powers: {beta: 2, elevator: 2}
      - - coefficient: -1.8266348870417388
          powers: {elevator: 1}
        - coefficient: 1.9177763929464537
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.009835458314969653
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.2966220534199846
          powers: {beta: 2, elevator: 2}
        - coefficient: -1.9493135060604085
          powers: {beta: 1, elevator: 2}
        - coefficient: 1.9088716864977167
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -1.8087616033577616
          powers: {elevator: 1}
        - coefficient: 1.990292451171303
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.3336066234738319
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.03103610836281199
          powers: {beta: 1, elevator: 1}
        - coefficient: 1.2304345647793793
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.6541905222960547
          powers: {elevator: 2}
        - coefficient: 42.353113703249
          powers: {alpha: 1, elevator: 2}
        - coefficient: -301.4103231927694
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -1.3959755823747289
          powers: {elevator: 1}
        - coefficient: -2.139634692846809
          powers: {elevator: 2}
        - coefficient: -3.4233282711862865
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.100831349331885
          powers: {beta: 2, elevator: 1}
        - coefficient: 12.555399301129308
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.4666898494638479
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -5.181657032462734
          powers: {elevator: 1}
        - coefficient: 24.685926649314663
          powers: {alpha: 1, elevator: 1}
        - coefficient: -48.304492633342136
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.08578533376358331
          powers: {elevator: 2}
        - coefficient: -0.38373486740464935
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.798330707011718
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -2.055554686896127
          powers: {elevator: 1}
        - coefficient: 1.5419191916754786
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.193607739249329
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.986635649239178
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.447300519699506
          powers: {beta: 2, elevator: 2}
        - coefficient: -1.7741174311808963
          powers: {beta: 1, elevator: 2}
        - coefficient: 7.101109750799237
          powers: {alpha: 1, beta: 1, elevator: 2}
      - - coefficient: -1.6717764381150444
          powers: {elevator: 1}
        - coefficient: 1.0915153887742146
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.489679974485406
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.6285603221483824
          powers: {elevator: 2}
        - coefficient: 30.81754815937086
          powers: {alpha: 1, elevator: 2}
        - coefficient: -66.78051889229029
          powers: {alpha: 2, elevator: 2}
        - coefficient: 1.261705187331071
          powers: {beta: 2, elevator: 2}
        - coefficient: -9.075273467675876
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: -1.8244091954131534
          powers: {elevator: 1}
        - coefficient: -0.08063598160370695
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.7063730064795382
          powers: {alpha: 1, elevator: 1}
        - coefficient: 16.094213201721594
          powers: {elevator: 2}
        - coefficient: -96.75647931530506
          powers: {alpha: 1, elevator: 2}
        - coefficient: 156.88708376819085
          powers: {alpha: 2, elevator: 2}
        - coefficient: 7.066478836833776
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.11261871706256864
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.5337537948616513
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: -2.4610789144337386
          powers: {elevator: 1}
        - coefficient: 0.9737749136968477
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.6848589126292834
          powers: {beta: 2, elevator: 2}
        - coefficient: -2.9805083578162
          powers: {elevator: 2}
        - coefficient: 1.8120336232296028
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.376297632175054
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -1.036040081948734
          powers: {elevator: 1}
        - coefficient: -0.723037002111414
          powers: {alpha: 1, elevator: 1}
        - coefficient: -13.6531784349753
          powers: {beta: 2, elevator: 2}
        - coefficient: 0.02984613251005722
          powers: {elevator: 2}
        - coefficient: 1.5269173731072367
          powers: {beta: 2, elevator: 1}
        - coefficient: 89.97076850468945
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -131.94001152408612
          powers: {alpha: 2, beta: 2, elevator: 2}
      - - coefficient: -2.2319907604052553
          powers: {elevator: 1}
        - coefficient: 1.1547234514436393
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.8551330669718833
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.15486962629819662
          powers: {elevator: 2}
        - coefficient: 1.236543898797307
          powers: {beta: 1, elevator: 2}
        - coefficient: 22.11210210832435
          powers: {beta: 2, elevator: 2}
        - coefficient: -101.24500020651989
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 109.25612306422668
          powers: {alpha: 2, beta: 2, elevator: 2}
      - - coefficient: -4.156650814994662
          powers: {elevator: 1}
        - coefficient: 18.0897464877807
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.778540105463132
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.2256638635725267
          powers: {elevator: 2}
        - coefficient: -30.491356862650644
          powers: {alpha: 2, elevator: 1}
        - coefficient: -7.2149028607638925
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -9.021499885601273
          powers: {elevator: 1}
        - coefficient: 44.74576499408458
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.14886624795633635
          powers: {beta: 2, elevator: 1}
        - coefficient: -68.48675595971365
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.441044736901121
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 2.4762408178956696
          powers: {beta: 2, elevator: 2}
      - - coefficient: -4.055746327749623
          powers: {elevator: 1}
        - coefficient: 5.05812138963332
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.7484417063345568
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.255141803410501
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -6.398407209196316
          powers: {elevator: 2}
        - coefficient: 10.595212882439034
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -2.1588570744285667
          powers: {elevator: 1}
        - coefficient: 1.2940651188577843
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.9576731095147806
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.9972159332627277
          powers: {elevator: 2}
        - coefficient: 7.084437665016992
          powers: {beta: 2, elevator: 2}
        - coefficient: -5.39818149776063
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: -1.7986961030240438
          powers: {elevator: 1}
        - coefficient: 1.4446684305360644
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.7589837167315535
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.970077836177746
          powers: {elevator: 2}
        - coefficient: -3.909040244965491
          powers: {alpha: 1, elevator: 2}
        - coefficient: 1.0856234908719586
          powers: {beta: 1, elevator: 2}
      - - coefficient: 32.10816494593366
          powers: {elevator: 1}
        - coefficient: 1.0576576859543938
          powers: {beta: 2, elevator: 1}
        - coefficient: -128.76965820941328
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.24960641347834467
          powers: {elevator: 2}
        - coefficient: 128.84018484929032
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.4466883529704895
          powers: {beta: 1, elevator: 2}
      - - coefficient: 33.78336063549409
          powers: {elevator: 1}
        - coefficient: 0.1142726337748387
          powers: {beta: 1, elevator: 1}
        - coefficient: -7.179153892694183
          powers: {elevator: 2}
        - coefficient: 16.815253104880398
          powers: {alpha: 1, elevator: 2}
        - coefficient: -126.70822944723572
          powers: {alpha: 1, elevator: 1}
        - coefficient: 117.44737638999243
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.9554756931943589
          powers: {beta: 2, elevator: 1}
      - - coefficient: -5.174719411151332
          powers: {elevator: 1}
        - coefficient: 6.140647118775811
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.9411090405117335
          powers: {beta: 2, elevator: 1}
        - coefficient: -6.614588271400027
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -9.763438825698186
          powers: {elevator: 2}
        - coefficient: 14.090481842643506
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -2.0219560616663848
          powers: {elevator: 1}
        - coefficient: 0.9268150158560525
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.3001680380034406
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.4044814486122739
          powers: {elevator: 2}
        - coefficient: 10.612100556246448
          powers: {beta: 2, elevator: 2}
        - coefficient: -7.588448347060564
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: -0.8908850157467627
          powers: {elevator: 1}
        - coefficient: 1.2867193282870621
          powers: {beta: 2, elevator: 1}
        - coefficient: 8.864178857694226
          powers: {elevator: 2}
        - coefficient: -13.357216535485776
          powers: {alpha: 1, elevator: 2}
        - coefficient: -0.43245940229416807
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.7153248784434652
          powers: {beta: 2, elevator: 2}
      - - coefficient: -17.080455612957415
          powers: {elevator: 1}
        - coefficient: 1.012225173890907
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.08826263658454636
          powers: {elevator: 2}
        - coefficient: 24.544605343767017
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.20060307960197057
          powers: {beta: 1, elevator: 2}
        - coefficient: -1.024933353902433
          powers: {beta: 2, elevator: 2}
      - - coefficient: -5.996805213589332
          powers: {elevator: 1}
        - coefficient: 8.02762126642809
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.9760633051635081
          powers: {alpha: 2, elevator: 1}
        - coefficient: -28.775650746972374
          powers: {elevator: 2}
        - coefficient: 47.60221697743377
          powers: {alpha: 1, elevator: 2}
        - coefficient: 1.2148918428584685
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.1741595042128064
          powers: {beta: 1, elevator: 2}
      - - coefficient: -0.9604641524356252
          powers: {elevator: 1}
        - coefficient: -4.88585111542111
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.21843418810984466
          powers: {beta: 2, elevator: 1}
        - coefficient: 6.46753910354659
          powers: {alpha: 2, elevator: 1}
        - coefficient: -21.606540827068113
          powers: {beta: 2, elevator: 2}
        - coefficient: 26.171565325472102
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -8.923361524556197
          powers: {elevator: 2}
        - coefficient: 10.860410989043762
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -0.098376454090921
          powers: {elevator: 1}
        - coefficient: -1.713966200869094
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.7537318312522165
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.21230605625709
          powers: {elevator: 2}
        - coefficient: 8.01037727869029
          powers: {beta: 2, elevator: 2}
        - coefficient: -27.47237714106626
          powers: {alpha: 1, elevator: 2}
        - coefficient: 15.396713370580583
          powers: {alpha: 2, elevator: 2}
      - - coefficient: -0.15004122914117332
          powers: {elevator: 1}
        - coefficient: 1.5459454841261278
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.0406627708069516
          powers: {alpha: 1, elevator: 1}
        - coefficient: 13.615735020968945
          powers: {elevator: 2}
        - coefficient: -1.7574052663727349
          powers: {beta: 2, elevator: 2}
        - coefficient: -16.069633887562752
          powers: {alpha: 1, elevator: 2}
      - - coefficient: -73.73661933109561
          powers: {elevator: 1}
        - coefficient: 0.9202130246837759
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.6580993006621655
          powers: {elevator: 2}
        - coefficient: 115.63768439380469
          powers: {alpha: 1, elevator: 1}
        - coefficient: 42.495827013333255
          powers: {alpha: 2, elevator: 1}
        - coefficient: -94.07673718088343
          powers: {alpha: 3, elevator: 1}
        - coefficient: -11.55969260752856
          powers: {beta: 2, elevator: 2}
        - coefficient: 17.279578871305727
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: -1.1372089331934352
          powers: {elevator: 1}
        - coefficient: 0.33290511832766523
          powers: {beta: 1, elevator: 2}
        - coefficient: -222.88968920156364
          powers: {elevator: 2}
        - coefficient: 380.4244787967166
          powers: {alpha: 1, elevator: 2}
        - coefficient: 94.08509362202996
          powers: {alpha: 2, elevator: 2}
        - coefficient: -284.04036443216694
          powers: {alpha: 3, elevator: 2}
        - coefficient: -3.7204654765394216
          powers: {beta: 2, elevator: 1}
        - coefficient: 5.961471016655341
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -28.887591048816464
          powers: {elevator: 1}
        - coefficient: 0.30426350268675406
          powers: {beta: 2, elevator: 1}
        - coefficient: 112.13205860930273
          powers: {alpha: 1, elevator: 1}
        - coefficient: -146.52335639978173
          powers: {alpha: 2, elevator: 1}
        - coefficient: 63.32508342364121
          powers: {alpha: 3, elevator: 1}
        - coefficient: -178.83117820041738
          powers: {beta: 2, elevator: 2}
        - coefficient: -25.17330412908837
          powers: {elevator: 2}
        - coefficient: 124.40650886199992
          powers: {alpha: 1, elevator: 2}
        - coefficient: -186.59820723469022
          powers: {alpha: 2, elevator: 2}
        - coefficient: 88.87210986951735
          powers: {alpha: 3, elevator: 2}
        - coefficient: 441.54849805619386
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -347.97294582027615
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: 84.66691653925822
          powers: {alpha: 3, beta: 2, elevator: 2}
      - - coefficient: -16.09673115139382
          powers: {elevator: 1}
        - coefficient: 2.8633185242353703
          powers: {beta: 2, elevator: 1}
        - coefficient: 106.88959432105496
          powers: {alpha: 1, elevator: 1}
        - coefficient: -183.2161129309599
          powers: {alpha: 2, elevator: 1}
        - coefficient: 92.69681916600958
          powers: {alpha: 3, elevator: 1}
        - coefficient: -44.263427649905964
          powers: {elevator: 2}
        - coefficient: 7.755770694701109
          powers: {beta: 2, elevator: 2}
        - coefficient: 189.68809717506548
          powers: {alpha: 1, elevator: 2}
        - coefficient: -277.03642063674977
          powers: {alpha: 2, elevator: 2}
        - coefficient: 132.22664638122973
          powers: {alpha: 3, elevator: 2}
      - - coefficient: -1.0505855005234872
          powers: {elevator: 1}
        - coefficient: 3.8760996261454657
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.3509213626926359
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.928387172739968
          powers: {elevator: 2}
        - coefficient: -2.704308367326956
          powers: {beta: 2, elevator: 2}
        - coefficient: -2.8046686875902003
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 10.302800082756672
          powers: {elevator: 1}
        - coefficient: -6.000907995170572
          powers: {beta: 2, elevator: 1}
        - coefficient: -10.90891956027246
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.5404971062606255
          powers: {elevator: 2}
        - coefficient: 7.933434595655367
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.626500040459694
          powers: {beta: 2, elevator: 2}
      - - coefficient: -4.858090460842305
          powers: {elevator: 1}
        - coefficient: 223.621029768532
          powers: {elevator: 2}
        - coefficient: -324.4013221032445
          powers: {alpha: 1, elevator: 2}
        - coefficient: 6.959120489079211
          powers: {alpha: 2, elevator: 2}
        - coefficient: 97.23083394937936
          powers: {alpha: 3, elevator: 2}
        - coefficient: 4.139830076622504
          powers: {alpha: 1, elevator: 1}
        - coefficient: -10.639645098166415
          powers: {beta: 2, elevator: 1}
        - coefficient: 12.597311977345202
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -6.001327888781765
          powers: {elevator: 1}
        - coefficient: 2.819153082483752
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.9321954554386338
          powers: {alpha: 2, elevator: 1}
        - coefficient: -15.42592766900119
          powers: {elevator: 2}
        - coefficient: 14.026463657231906
          powers: {alpha: 1, elevator: 2}
        - coefficient: 0.12609763362880605
          powers: {beta: 2, elevator: 1}
      - - coefficient: -39.07446435058273
          powers: {elevator: 1}
        - coefficient: 56.958367037826626
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.7180800065019104
          powers: {beta: 2, elevator: 1}
        - coefficient: -27.353540045409964
          powers: {elevator: 2}
        - coefficient: 23.609556786250923
          powers: {alpha: 1, elevator: 2}
        - coefficient: 4.36749008465665
          powers: {beta: 2, elevator: 2}
        - coefficient: -20.515514335752286
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -4.568350373093498
          powers: {elevator: 1}
        - coefficient: 3.6392430923376744
          powers: {alpha: 1, elevator: 1}
        - coefficient: 9.187588519120318
          powers: {beta: 2, elevator: 1}
        - coefficient: -168.90061340807202
          powers: {elevator: 2}
        - coefficient: 300.89602199811566
          powers: {alpha: 1, elevator: 2}
        - coefficient: -133.8177615913453
          powers: {alpha: 2, elevator: 2}
        - coefficient: -7.403016671406192
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 2.7671337380939556
          powers: {elevator: 1}
        - coefficient: -2.97936762327599
          powers: {alpha: 1, elevator: 1}
        - coefficient: 160.44215037595038
          powers: {beta: 2, elevator: 1}
        - coefficient: -385.95005731320566
          powers: {beta: 2, elevator: 2}
        - coefficient: 817.5216168207603
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -429.1089375972705
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: 2.675455008847025
          powers: {elevator: 2}
        - coefficient: -2.6823472759125955
          powers: {alpha: 1, elevator: 2}
        - coefficient: -591.1972665980805
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 668.6276275943118
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -239.6802028284201
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -4.09863360323885
          powers: {elevator: 1}
        - coefficient: 0.1819614795367062
          powers: {elevator: 2}
        - coefficient: 3.0556015387059094
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.22750611052431724
          powers: {beta: 2, elevator: 2}
        - coefficient: -2.7000226528329474
          powers: {beta: 2, elevator: 1}
        - coefficient: -186.49830039783456
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 349.1902525656936
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -161.7767452822952
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.5912428759494136
          powers: {beta: 1, elevator: 2}
      - - coefficient: -10.251149816957465
          powers: {elevator: 2}
        - coefficient: 24.751130980255464
          powers: {beta: 2, elevator: 1}
        - coefficient: -44.78486590640536
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -5.28452257072948
          powers: {elevator: 1}
        - coefficient: 4.18330641108266
          powers: {alpha: 1, elevator: 1}
        - coefficient: 8.786019445116052
          powers: {alpha: 1, elevator: 2}
        - coefficient: 20.1942480011286
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -28.72511557423087
          powers: {elevator: 2}
        - coefficient: 18.028326539282048
          powers: {beta: 2, elevator: 2}
        - coefficient: -11.308329620662008
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 13.260343232641652
          powers: {beta: 2, elevator: 1}
        - coefficient: -9.922257133015158
          powers: {elevator: 1}
        - coefficient: 7.759409260597308
          powers: {alpha: 1, elevator: 1}
        - coefficient: 22.961719665786088
          powers: {alpha: 1, elevator: 2}
        - coefficient: -20.928894300368004
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 9.16194504319411
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -6.537507049518224
          powers: {elevator: 1}
        - coefficient: 5.036984561137247
          powers: {alpha: 1, elevator: 1}
        - coefficient: -480.8391969838123
          powers: {beta: 2, elevator: 2}
        - coefficient: 771.4211034632153
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -309.6445242484887
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: 1.5109585941719679
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.4774841426542061
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 24.908280305459577
          powers: {elevator: 1}
        - coefficient: 399.8236668124489
          powers: {beta: 2, elevator: 2}
        - coefficient: -434.4366842075964
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 92.57524909109488
          powers: {alpha: 2, beta: 2, elevator: 2}
        - coefficient: -40.88533361961603
          powers: {alpha: 1, elevator: 1}
        - coefficient: 16.456994039301872
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -4.70636352516582
          powers: {elevator: 1}
        - coefficient: -2.7866684489170885
          powers: {beta: 2, elevator: 1}
        - coefficient: 34.67754691653216
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -26.074607357796054
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 32.325720838608895
          powers: {elevator: 2}
        - coefficient: -46.83506944460583
          powers: {alpha: 1, elevator: 2}
        - coefficient: 17.062117272200073
          powers: {alpha: 2, elevator: 2}
        - coefficient: 3.269602534859943
          powers: {alpha: 1, elevator: 1}
        - coefficient: 256.50438457892113
          powers: {beta: 2, elevator: 2}
        - coefficient: -433.60504286492767
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 184.6494328618136
          powers: {alpha: 2, beta: 2, elevator: 2}
      - - coefficient: 0.9316331380147472
          powers: {elevator: 2}
        - coefficient: -19.15570100483903
          powers: {beta: 2, elevator: 1}
        - coefficient: 15.071341220434427
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.018228502174955176
          powers: {elevator: 1}
        - coefficient: -25.718197845600038
          powers: {beta: 2, elevator: 2}
        - coefficient: 18.65309493950861
          powers: {alpha: 1, beta: 2, elevator: 2}
      - - coefficient: -41.262360734565725
          powers: {elevator: 2}
        - coefficient: 32.492255122122884
          powers: {alpha: 1, elevator: 2}
        - coefficient: -4.59266210485421
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.694691327286076
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -12.413545383613098
          powers: {elevator: 1}
        - coefficient: 9.697307795616453
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 18.051105294840497
          powers: {beta: 2, elevator: 2}
        - coefficient: -14.08639080064385
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 4.381798191849386
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.9144268843693844
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -7.36741686139416
          powers: {elevator: 1}
        - coefficient: 5.711070892187423
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 222.18758662428277
          powers: {beta: 2, elevator: 2}
        - coefficient: -4.953832585579372
          powers: {elevator: 1}
        - coefficient: 3.451242043864811
          powers: {alpha: 1, elevator: 1}
        - coefficient: -153.7607576999206
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: -0.1248542655325424
          powers: {elevator: 2}
        - coefficient: -5.3075893165939325
          powers: {beta: 2, elevator: 1}
      - - coefficient: 36.092298319110235
          powers: {beta: 2, elevator: 1}
        - coefficient: -6.053192924961785
          powers: {elevator: 1}
        - coefficient: 4.181683747062334
          powers: {alpha: 1, elevator: 1}
        - coefficient: -53.56934306987776
          powers: {beta: 2, elevator: 2}
        - coefficient: 45.11588084275655
          powers: {alpha: 1, beta: 2, elevator: 2}
        - coefficient: 0.31193758969094104
          powers: {elevator: 2}
        - coefficient: -29.54154510514775
          powers: {alpha: 1, beta: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      blend_input_2: elevator
      centers_2: [-0.4363323129985824, -0.2617993877991494, -0.08726646259971647, 0.08726646259971647,
        0.2617993877991494]
      width_2: 0.02617993877991494
      scale: 1.0
    - kind: blended
      name: Cm_aileron
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 158.30649742760042
          powers: {aileron: 2, beta: 4}
        - coefficient: 1371.2135445382962
          powers: {aileron: 2, alpha: 1, beta: 4}
        - coefficient: 8157.286141300858
          powers: {aileron: 2, alpha: 2, beta: 4}
        - coefficient: 19442.611896731098
          powers: {aileron: 2, alpha: 3, beta: 4}
        - coefficient: 0.04074108518188499
          powers: {aileron: 2}
        - coefficient: 9.377389247953262
          powers: {aileron: 2, alpha: 1}
        - coefficient: -2.5739864620486976
          powers: {aileron: 4}
        - coefficient: -99.68649059368973
          powers: {aileron: 4, alpha: 1}
        - coefficient: -402.5065864014114
          powers: {aileron: 4, beta: 4}
        - coefficient: -6.567588249214848
          powers: {aileron: 2, beta: 2}
      - - coefficient: -48.94381692014916
          powers: {aileron: 2, beta: 4}
        - coefficient: -49.87769961370218
          powers: {aileron: 4, beta: 2}
        - coefficient: 463.4049792034617
          powers: {aileron: 2, alpha: 1, beta: 4}
        - coefficient: -51.615315877687166
          powers: {aileron: 4, beta: 4}
        - coefficient: 633.9175263603499
          powers: {aileron: 4, alpha: 1, beta: 4}
        - coefficient: -2.4641295765010867
          powers: {aileron: 2}
        - coefficient: 22.126564316444814
          powers: {aileron: 4}
      - - coefficient: -26.23163691819543
          powers: {aileron: 2, beta: 4}
        - coefficient: 68.5881120959528
          powers: {aileron: 2, alpha: 1, beta: 4}
        - coefficient: -0.42367776361502263
          powers: {aileron: 2}
      - - coefficient: -0.13618892667577034
          powers: {aileron: 2}
      - - coefficient: -1.3412371826485672
          powers: {aileron: 2}
        - coefficient: 11.1473614697198
          powers: {aileron: 4}
      - - coefficient: 0.6071790699413138
          powers: {aileron: 2}
        - coefficient: 2.6574978638362174
          powers: {aileron: 2, beta: 2}
        - coefficient: -5.236415569772968
          powers: {aileron: 2, alpha: 1}
        - coefficient: 12.786400943838244
          powers: {aileron: 4}
      - - coefficient: 10.54856266495428
          powers: {aileron: 2}
        - coefficient: -64.65568260411727
          powers: {aileron: 4}
        - coefficient: 5.667344710026204
          powers: {aileron: 2, beta: 2}
        - coefficient: -18.60547042060591
          powers: {aileron: 2, alpha: 1}
        - coefficient: 113.71771916361303
          powers: {aileron: 4, alpha: 1}
        - coefficient: -52.233702881956795
          powers: {aileron: 4, beta: 4}
      - - coefficient: -4.392932876019961
          powers: {aileron: 2}
        - coefficient: 26.739325926291663
          powers: {aileron: 4}
        - coefficient: 59.65611185111682
          powers: {aileron: 2, beta: 4}
        - coefficient: -74.15457766611185
          powers: {aileron: 2, alpha: 1, beta: 4}
        - coefficient: 1037.3100867821083
          powers: {aileron: 4, beta: 4}
        - coefficient: -2767.3475121336737
          powers: {aileron: 4, alpha: 1, beta: 4}
        - coefficient: 1740.43586685232
          powers: {aileron: 4, alpha: 2, beta: 4}
        - coefficient: 8.749039240694731
          powers: {aileron: 2, beta: 2}
      - - coefficient: 14.926963740653937
          powers: {aileron: 2, beta: 2}
        - coefficient: 1231.9972948031034
          powers: {aileron: 4, beta: 4}
        - coefficient: -1089.8166473722479
          powers: {aileron: 4, alpha: 1, beta: 4}
        - coefficient: -4.5591330597695965
          powers: {aileron: 2}
        - coefficient: 30.619358064383743
          powers: {aileron: 4}
        - coefficient: -35.97529368088323
          powers: {aileron: 2, beta: 4}
        - coefficient: -3073.613936729039
          powers: {aileron: 4, beta: 2}
        - coefficient: 5095.056385296584
          powers: {aileron: 4, alpha: 1, beta: 2}
        - coefficient: -2105.7819853595056
          powers: {aileron: 4, alpha: 2, beta: 2}
      - - coefficient: -18.039498235308304
          powers: {aileron: 2, beta: 2}
        - coefficient: 7.47933218628695
          powers: {aileron: 2, alpha: 1, beta: 2}
        - coefficient: -4.336198723475818
          powers: {aileron: 2}
        - coefficient: 790.659994907833
          powers: {aileron: 4, beta: 2}
        - coefficient: -576.1980065109665
          powers: {aileron: 4, alpha: 1, beta: 2}
        - coefficient: 31.977931895609505
          powers: {aileron: 4}
        - coefficient: -170.56802433352152
          powers: {aileron: 4, beta: 4}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: polynomial
      name: Cm_rudder
      terms:
      - coefficient: -27.492865379825055
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 16.951409261847854
        powers: {alpha: 6, rudder: 2}
      - coefficient: -161.40739053700557
        powers: {alpha: 2, beta: 4, rudder: 4}
      - coefficient: -54.973259564385195
        powers: {alpha: 5, rudder: 2}
      - coefficient: 80.87954184211237
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 73.83100412955156
        powers: {alpha: 6, beta: 3, rudder: 3}
      - coefficient: -2.566870461402456
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: 6.82436015991009
        powers: {alpha: 2, rudder: 2}
      - coefficient: 67.247411023403
        powers: {alpha: 4, rudder: 2}
      - coefficient: -81.47398526301708
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -9.923640402926301
        powers: {alpha: 6, rudder: 4}
      - coefficient: 13.234377552936795
        powers: {alpha: 5, rudder: 4}
      - coefficient: 28.63273472706222
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -0.1512031628462758
        powers: {beta: 1, rudder: 1}
      - coefficient: 191.0326250475976
        powers: {alpha: 3, beta: 4, rudder: 4}
      - coefficient: 4.8054948066047745
        powers: {alpha: 4, beta: 2, rudder: 2}
      - coefficient: 3.130981915584509
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 10.983122380814914
        powers: {alpha: 6, beta: 1, rudder: 3}
      - coefficient: -37.14428306553671
        powers: {alpha: 3, rudder: 2}
      - coefficient: 0.12156034448833986
        powers: {rudder: 2}
      - coefficient: -251.31293752864508
        powers: {alpha: 5, beta: 3, rudder: 3}
      - coefficient: 254.60827301137596
        powers: {alpha: 4, beta: 3, rudder: 3}
      - coefficient: -1.8986151414114616
        powers: {alpha: 1, beta: 3, rudder: 1}
      - coefficient: -12.648285404711768
        powers: {alpha: 5, beta: 1, rudder: 3}
      - coefficient: 48.07561937535016
        powers: {alpha: 6, beta: 4, rudder: 2}
      - coefficient: -97.35095916791666
        powers: {alpha: 5, beta: 4, rudder: 2}
      - coefficient: 35.73406225436592
        powers: {alpha: 3, beta: 4, rudder: 2}
      - coefficient: 1.4823920341890213
        powers: {beta: 4, rudder: 2}
      - coefficient: -72.83982747100316
        powers: {alpha: 3, beta: 3, rudder: 3}
      - coefficient: -9.340654008567228
        powers: {alpha: 6, beta: 2, rudder: 4}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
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
      name: Cn_aileron
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 2.8071429641194663
          powers: {aileron: 2, beta: 3}
        - coefficient: -16.65937777093553
          powers: {aileron: 4, beta: 3}
        - coefficient: -0.24803252754473018
          powers: {aileron: 2, beta: 1}
      - - coefficient: 0.6402994549544514
          powers: {aileron: 2, beta: 3}
        - coefficient: -1.8818155792359765
          powers: {aileron: 4, beta: 3}
      - - coefficient: 0.678378824777564
          powers: {aileron: 2, beta: 3}
        - coefficient: -5.565129852201733
          powers: {aileron: 4, beta: 3}
      - - coefficient: 2.214704974993761
          powers: {aileron: 2, beta: 3}
        - coefficient: -13.205484730009495
          powers: {aileron: 4, beta: 3}
      - - coefficient: -1.345080031283624
          powers: {aileron: 2, beta: 3}
        - coefficient: 4.861285816253732
          powers: {aileron: 4, beta: 3}
      - - coefficient: 12.548691303549244
          powers: {aileron: 2, beta: 3}
        - coefficient: -15.45960952628433
          powers: {aileron: 4, beta: 3}
        - coefficient: 0.008794998293377094
          powers: {aileron: 1}
        - coefficient: -20.487587601006116
          powers: {aileron: 2, alpha: 1, beta: 3}
        - coefficient: 56.980165081313274
          powers: {aileron: 2, beta: 1}
        - coefficient: -326.6975088801899
          powers: {aileron: 2, alpha: 1, beta: 1}
        - coefficient: 626.860489025775
          powers: {aileron: 2, alpha: 2, beta: 1}
        - coefficient: -401.79812948482567
          powers: {aileron: 2, alpha: 3, beta: 1}
      - - coefficient: 122.41581831257962
          powers: {aileron: 2, beta: 3}
        - coefficient: -387.11030139228427
          powers: {aileron: 2, alpha: 1, beta: 3}
        - coefficient: 336.81732634933127
          powers: {aileron: 2, alpha: 2, beta: 3}
        - coefficient: -38.37047600224453
          powers: {aileron: 2, alpha: 3, beta: 3}
        - coefficient: 252.81630541328514
          powers: {aileron: 4, beta: 3}
        - coefficient: -374.9079652540988
          powers: {aileron: 4, alpha: 1, beta: 3}
        - coefficient: 304.8928404559818
          powers: {aileron: 4, beta: 1}
        - coefficient: -1090.2103888520264
          powers: {aileron: 4, alpha: 1, beta: 1}
        - coefficient: 947.3471177407531
          powers: {aileron: 4, alpha: 2, beta: 1}
        - coefficient: -66.99676112667727
          powers: {aileron: 2, beta: 1}
        - coefficient: 244.32214994409716
          powers: {aileron: 2, alpha: 1, beta: 1}
        - coefficient: -240.0956720236357
          powers: {aileron: 2, alpha: 2, beta: 1}
        - coefficient: 39.39336513652607
          powers: {aileron: 2, alpha: 3, beta: 1}
      - - coefficient: 455.2343631089294
          powers: {aileron: 2, beta: 1}
        - coefficient: -976.6959846802455
          powers: {aileron: 2, alpha: 1, beta: 1}
        - coefficient: 525.418376169892
          powers: {aileron: 2, alpha: 2, beta: 1}
        - coefficient: 4579.783494710863
          powers: {aileron: 4, beta: 3}
        - coefficient: -10006.388673445777
          powers: {aileron: 4, alpha: 1, beta: 3}
        - coefficient: 5496.165327485559
          powers: {aileron: 4, alpha: 2, beta: 3}
        - coefficient: -3590.3327491120567
          powers: {aileron: 4, beta: 1}
        - coefficient: 7711.875298198356
          powers: {aileron: 4, alpha: 1, beta: 1}
        - coefficient: -4152.023641290753
          powers: {aileron: 4, alpha: 2, beta: 1}
        - coefficient: -682.5305158366439
          powers: {aileron: 2, beta: 3}
        - coefficient: 1477.2087139529863
          powers: {aileron: 2, alpha: 1, beta: 3}
        - coefficient: -804.1217572190551
          powers: {aileron: 2, alpha: 2, beta: 3}
      - - coefficient: -138.51502388750083
          powers: {aileron: 2, beta: 1}
        - coefficient: -1683.6592598808109
          powers: {aileron: 4, beta: 3}
        - coefficient: 128.66257620994205
          powers: {aileron: 2, alpha: 1, beta: 1}
        - coefficient: 1554.02032208479
          powers: {aileron: 4, alpha: 1, beta: 3}
        - coefficient: 1143.702098202723
          powers: {aileron: 4, beta: 1}
        - coefficient: -1051.2475175197965
          powers: {aileron: 4, alpha: 1, beta: 1}
        - coefficient: 219.92641740522134
          powers: {aileron: 2, beta: 3}
        - coefficient: -205.54368873368747
          powers: {aileron: 2, alpha: 1, beta: 3}
      - - coefficient: 14.504659838213007
          powers: {aileron: 2, beta: 1}
        - coefficient: 1434.6022128993536
          powers: {aileron: 4, beta: 3}
        - coefficient: -267.2348605118624
          powers: {aileron: 4, beta: 1}
        - coefficient: -56.38755821128202
          powers: {aileron: 2, beta: 3}
        - coefficient: 14.189321928896664
          powers: {aileron: 2, alpha: 1, beta: 1}
        - coefficient: 0.7925988287537153
          powers: {aileron: 2, alpha: 2, beta: 1}
        - coefficient: -1153.1275312978257
          powers: {aileron: 4, alpha: 1, beta: 3}
        - coefficient: 270.02601089890675
          powers: {aileron: 4, alpha: 2, beta: 3}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: polynomial
      name: Cn_rudder
      terms:
      - coefficient: -7.348302245389332
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 1.0873318514565296
        powers: {alpha: 6, rudder: 1}
      - coefficient: -0.1487823753117253
        powers: {rudder: 1}
      - coefficient: 15.556881403066697
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 1.9034934847524416
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: -2.412229244626138
        powers: {alpha: 6, rudder: 3}
      - coefficient: 87.81976750273688
        powers: {alpha: 5, beta: 3, rudder: 4}
      - coefficient: -1.897553632782106
        powers: {alpha: 5, rudder: 1}
      - coefficient: -0.7915308293685847
        powers: {alpha: 1, beta: 1, rudder: 2}
      - coefficient: 0.9238490398813464
        powers: {alpha: 3, rudder: 1}
      - coefficient: 12.155641029101355
        powers: {alpha: 3, beta: 3, rudder: 2}
      - coefficient: 5.296032489359774
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 3.0083696498099743
        powers: {alpha: 6, beta: 2, rudder: 3}
      - coefficient: -8.15142274544836
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 0.1447780398624329
        powers: {beta: 2, rudder: 1}
      - coefficient: 3.9878089246663007
        powers: {alpha: 5, rudder: 3}
      - coefficient: -1.5913795525594279
        powers: {alpha: 3, rudder: 3}
      - coefficient: -10.027146611322502
        powers: {alpha: 4, beta: 2, rudder: 3}
      - coefficient: -2.23495381582374
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -0.3500089055744148
        powers: {beta: 1, rudder: 4}
      - coefficient: 4.840490542049819
        powers: {alpha: 1, beta: 1, rudder: 4}
      - coefficient: 19.97063486596272
        powers: {alpha: 6, beta: 3, rudder: 2}
      - coefficient: -34.6854179856263
        powers: {alpha: 5, beta: 3, rudder: 2}
      - coefficient: -3.487270269255703
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: -21.465208569771463
        powers: {alpha: 2, beta: 3, rudder: 4}
      - coefficient: -14.978877075702528
        powers: {alpha: 4, beta: 1, rudder: 4}
      - coefficient: 0.10404781237681981
        powers: {rudder: 3}
      - coefficient: 6.822302419369495
        powers: {alpha: 3, beta: 2, rudder: 3}
      - coefficient: 6.48994464974021
        powers: {alpha: 6, beta: 1, rudder: 4}
      - coefficient: -56.60047763381129
        powers: {alpha: 6, beta: 3, rudder: 4}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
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
