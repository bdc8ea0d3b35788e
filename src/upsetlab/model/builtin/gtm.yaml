# NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF, alpha -5..85 deg, beta +-45 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py gtm   (about 303 s)
# Identified from the reference table model 'gtm-tables' (data in ../shared/data,
# not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward
# selection, fewest terms meeting an error budget per part); parts the stall makes too
# nonlinear for one polynomial are Gaussian-blended in alpha (pieces fitted in alpha-c_i).
# Increments of aileron, rudder: one part per table breakpoint (label
# surface+-deg): a function of (alpha, beta) times the deflection held to 0..it.
# Validity box (rad; rates non-dimensional): alpha [-0.08727, 1.484], beta [-0.7854, 0.7854], p_hat [-0.107, 0.107], q_hat [-0.0075, 0.0075], r_hat [-0.112, 0.112], elevator [-0.5236, 0.3491], aileron [-0.3491, 0.3491], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 4.63 %, 1210 terms, cond 90245  (static:b158, elevator:b414, aileron-20:b95, aileron-10:b96, aileron+10:b96, aileron+20:b95, rudder-30:p30, rudder-10:b53, rudder+10:b53, rudder+30:p30, q_hat:b90)
#   CY: 3.40 %, 691 terms, cond 248114  (static:b42, aileron-20:b82, aileron-10:b74, aileron+10:b74, aileron+20:b82, rudder-30:b69, rudder-10:b73, rudder+10:b73, rudder+30:b69, p_hat:b39, r_hat:p14)
#   CZ: 1.70 %, 820 terms, cond 11926  (static:b111, elevator:b356, aileron-20:b61, aileron-10:b44, aileron+10:b44, aileron+20:b61, rudder-30:p4, rudder-10:b48, rudder+10:b48, rudder+30:p4, q_hat:b39)
#   Cl: 4.61 %, 895 terms, cond 101645  (static:b80, aileron-20:b149, aileron-10:b141, aileron+10:b141, aileron+20:b149, rudder-30:p30, rudder-10:p30, rudder+10:p30, rudder+30:p30, p_hat:b65, r_hat:b50)
#   Cm: 3.06 %, 1228 terms, cond 16671  (static:b153, elevator:b395, aileron-20:b96, aileron-10:b100, aileron+10:b100, aileron+20:b96, rudder-30:b68, rudder-10:b56, rudder+10:b56, rudder+30:b68, q_hat:b40)
#   Cn: 6.10 %, 1130 terms, cond 466994  (static:b118, aileron-20:b130, aileron-10:b109, aileron+10:b109, aileron+20:b130, rudder-30:b125, rudder-10:b86, rudder+10:b86, rudder+30:b125, p_hat:b52, r_hat:b60)
# Damage increments (fraction parameter damage.<name>), identified over alpha -5..30 deg, beta +-15 deg (inputs held there); rms error of each
# case's total increment there, % of the rms coefficient (its share):
#   rudder: CX 6.23 (16.5), CY 8.43 (43.3), CZ 0.98 (1.0), Cl 4.42 (20.4), Cm 3.18 (4.5), Cn 4.30 (80.7)
#   vertical_tail: CX 7.14 (21.6), CY 6.36 (62.4), CZ 1.38 (1.4), Cl 4.71 (31.8), Cm 4.11 (5.6), Cn 4.56 (119.9)
#   left_outboard_flap: CX 5.00 (12.8), CY 2.42 (2.4), CZ 1.69 (5.8), Cl 4.15 (35.8), Cm 2.62 (5.8), Cn 3.02 (4.4)
#   left_wingtip: CX 7.55 (19.3), CY 5.80 (5.8), CZ 2.36 (6.0), Cl 5.55 (60.5), Cm 3.29 (9.3), Cn 3.02 (3.2)
#   left_elevator: CX 17.08 (22.0), CY 1.63 (1.6), CZ 2.41 (5.7), Cl 3.60 (3.6), Cm 3.15 (37.7), Cn 2.06 (4.2)
#   left_stabilizer: CX 8.95 (17.4), CY 2.75 (2.7), CZ 1.99 (9.0), Cl 3.19 (13.0), Cm 3.48 (57.9), Cn 2.99 (7.0)
#   (198 terms in all damage increments)
# Total 5974 terms. Mass, geometry, effectors and engines as in the reference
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
    - kind: blended
      name: CX_aileron-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 1.0220308714998863
          powers: {aileron: 1}
        - coefficient: 14.770851503122342
          powers: {alpha: 1, aileron: 1}
        - coefficient: 53.396251513893816
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.001009169554149896
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.4271042105826836
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2.880624602900308
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -5.409381851739184
          powers: {beta: 2, aileron: 1}
        - coefficient: -22.425572763540014
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -2.603464738839375
          powers: {aileron: 1}
        - coefficient: -24.213041796297517
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.450543005675691
          powers: {beta: 2, aileron: 1}
        - coefficient: -95.95290660424133
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 344.4670759768739
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -166.75632595750793
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1196.5786208173986
          powers: {alpha: 3, aileron: 1}
        - coefficient: -3423.9134712305736
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 14.119281121266695
          powers: {aileron: 1}
        - coefficient: 2.1449922407348687
          powers: {alpha: 1, aileron: 1}
        - coefficient: -359.01198009147396
          powers: {alpha: 2, aileron: 1}
        - coefficient: 484.4786412679325
          powers: {alpha: 3, aileron: 1}
        - coefficient: 8.73447641750695
          powers: {beta: 2, aileron: 1}
        - coefficient: 46.019083239412666
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -222.39652186467185
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.6952650663364112
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.20613166357164953
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.041248387071256
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.8121020017465872
          powers: {beta: 6, aileron: 1}
        - coefficient: 21.558867944422307
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -292.79719266263834
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: 11.478217124594646
          powers: {aileron: 1}
        - coefficient: 1.1008046821995963
          powers: {beta: 2, aileron: 1}
        - coefficient: 29.811405078264524
          powers: {beta: 6, aileron: 1}
        - coefficient: -64.91075979465276
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -8.018431507526012
          powers: {alpha: 1, aileron: 1}
        - coefficient: -103.49500538721924
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.4618398342966024
          powers: {beta: 4, aileron: 1}
        - coefficient: 147.51726442255222
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.40021955971147843
          powers: {aileron: 1}
        - coefficient: 0.005454205358192612
          powers: {beta: 2, aileron: 1}
      - - coefficient: -6.112299147843987
          powers: {aileron: 1}
        - coefficient: 12.828870692753894
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.04900512351565538
          powers: {beta: 2, aileron: 1}
        - coefficient: 12.703599619737075
          powers: {alpha: 2, aileron: 1}
        - coefficient: -30.617658561295535
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 17.482491902566263
          powers: {aileron: 1}
        - coefficient: -43.737755539173804
          powers: {alpha: 1, aileron: 1}
        - coefficient: 27.79421657978323
          powers: {alpha: 2, aileron: 1}
        - coefficient: 2.5194973969245034
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.682241767424892
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.01673180077229387
          powers: {beta: 1, aileron: 1}
        - coefficient: 8.64370096643933
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -3.96433001431734
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -4.099607157663954
          powers: {aileron: 1}
        - coefficient: -1.2454541272451434
          powers: {alpha: 1, aileron: 1}
        - coefficient: 15.931995700738383
          powers: {alpha: 2, aileron: 1}
        - coefficient: -3.765687804975566
          powers: {beta: 2, aileron: 1}
        - coefficient: 68.09596123499453
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -133.89296511364608
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 69.54406732149378
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 8.531753912980447
          powers: {beta: 4, aileron: 1}
        - coefficient: -132.8493354651148
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 258.2693146835246
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -134.10173620601452
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -10.664162624768906
          powers: {alpha: 3, aileron: 1}
        - coefficient: -3.756851747543032
          powers: {beta: 6, aileron: 1}
        - coefficient: 7.4985879820717205
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -3.76845292607334
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.021306797222575554
          powers: {beta: 1, aileron: 1}
      - - coefficient: 372.48442267102234
          powers: {beta: 2, aileron: 1}
        - coefficient: -1007.6071829674036
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 891.7483548475144
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.8346469517735544
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.003987462509893
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -518.9615017458318
          powers: {beta: 4, aileron: 1}
        - coefficient: 1466.537163133247
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1347.4770611821764
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 403.9607879272456
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -258.2137367165882
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 17.52740790437038
          powers: {aileron: 1}
        - coefficient: -29.37860437357342
          powers: {alpha: 1, aileron: 1}
        - coefficient: 12.327320366495137
          powers: {alpha: 2, aileron: 1}
        - coefficient: -2.195182131298206
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 18.863974798880196
          powers: {beta: 2, aileron: 1}
        - coefficient: 12.818920773177684
          powers: {aileron: 1}
        - coefficient: 369.95844392331446
          powers: {beta: 4, aileron: 1}
        - coefficient: -30.639474433458187
          powers: {alpha: 1, aileron: 1}
        - coefficient: 23.568254931559668
          powers: {alpha: 2, aileron: 1}
        - coefficient: -207.97600846578183
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -599.1197728123401
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 242.69445489354914
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -5.840586731342064
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.7976220144111981
          powers: {beta: 1, aileron: 1}
        - coefficient: 298.82681469447107
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -115.43897931803095
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.6824278802123682
          powers: {alpha: 1, beta: 1, aileron: 1}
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
      name: CX_aileron-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 4.365973377928467
          powers: {aileron: 1}
        - coefficient: 14.225867447178272
          powers: {alpha: 1, aileron: 1}
        - coefficient: -21.13873594833261
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.08359688281878948
          powers: {beta: 4, aileron: 1}
        - coefficient: 3.3105562644335604
          powers: {beta: 2, aileron: 1}
        - coefficient: 13.965492054686282
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.10920018907397376
          powers: {aileron: 1}
        - coefficient: -4.469647078986103
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.10421968945392625
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -546.4277856236266
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 125.64704432056891
          powers: {alpha: 1, aileron: 1}
        - coefficient: -65.71943712436673
          powers: {alpha: 2, aileron: 1}
        - coefficient: 4362.110560725037
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.004171900418110562
          powers: {beta: 6, aileron: 1}
      - - coefficient: -28.363706813064017
          powers: {aileron: 1}
        - coefficient: -25.741759142391974
          powers: {alpha: 1, aileron: 1}
        - coefficient: 662.0602712808602
          powers: {alpha: 2, aileron: 1}
        - coefficient: -71.22100702739847
          powers: {alpha: 3, aileron: 1}
        - coefficient: 10.448297018069024
          powers: {beta: 2, aileron: 1}
        - coefficient: 112.31190945290928
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1266.7649984793277
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2028.9008144860354
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 11.667819052275028
          powers: {beta: 4, aileron: 1}
        - coefficient: -86.74531449268409
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 786.9306938309732
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 205.6676039120837
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -24.88943767686949
          powers: {aileron: 1}
        - coefficient: 44.61130324613519
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.11185125079883028
          powers: {beta: 3, aileron: 1}
        - coefficient: -9.539604066299024
          powers: {alpha: 1, aileron: 1}
        - coefficient: 130.12466688480617
          powers: {alpha: 2, aileron: 1}
        - coefficient: 239.20822676421054
          powers: {alpha: 3, aileron: 1}
        - coefficient: -123.85369160665545
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -101.1290812015618
          powers: {beta: 4, aileron: 1}
        - coefficient: 247.44300329555966
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -29.92431284221314
          powers: {aileron: 1}
        - coefficient: -0.049804724099203536
          powers: {beta: 6, aileron: 1}
        - coefficient: 57.0126315147589
          powers: {alpha: 1, aileron: 1}
        - coefficient: 12.339175449949652
          powers: {beta: 2, aileron: 1}
        - coefficient: -22.582013625128198
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -19.670356695522063
          powers: {beta: 4, aileron: 1}
        - coefficient: 36.608373098992075
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -13.085864379459567
          powers: {aileron: 1}
        - coefficient: 29.830239263503692
          powers: {alpha: 1, aileron: 1}
        - coefficient: -14.497264295588772
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.05604795815023005
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.26022554349472166
          powers: {beta: 4, aileron: 1}
      - - coefficient: -17.48653517813339
          powers: {aileron: 1}
        - coefficient: 45.724465449350625
          powers: {alpha: 1, aileron: 1}
        - coefficient: -30.355792752690885
          powers: {alpha: 2, aileron: 1}
        - coefficient: 8.856138507060052
          powers: {beta: 4, aileron: 1}
        - coefficient: -4.669568188913658
          powers: {beta: 2, aileron: 1}
        - coefficient: 6.713703457382585
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -12.557719861695455
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 13.350508840817092
          powers: {aileron: 1}
        - coefficient: -19.593519974872212
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.609221105559171
          powers: {alpha: 2, aileron: 1}
        - coefficient: 22.40618490112819
          powers: {beta: 2, aileron: 1}
        - coefficient: -153.1223615211501
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 250.96078527440812
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -120.31580256859439
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -25.522782914097238
          powers: {beta: 4, aileron: 1}
        - coefficient: 231.86199746252996
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -410.1791035048996
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 204.37746122062813
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 9.009646424466858
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -388.84486770056037
          powers: {beta: 2, aileron: 1}
        - coefficient: 1046.6587197503934
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -911.456619893326
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 256.1209515108664
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -22.834297167109604
          powers: {aileron: 1}
        - coefficient: 38.34775590626167
          powers: {alpha: 1, aileron: 1}
        - coefficient: -16.104286406470273
          powers: {alpha: 2, aileron: 1}
        - coefficient: 519.1204028190588
          powers: {beta: 4, aileron: 1}
        - coefficient: -1488.4182791363696
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1368.2341769930886
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -404.9002277349909
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 6.057329691563442
          powers: {beta: 1, aileron: 1}
        - coefficient: -10.489886400534536
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 4.514757124776808
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -1.157173672225676
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.9294032940607668
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -156.02647648475025
          powers: {beta: 4, aileron: 1}
        - coefficient: 279.8866484347802
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -120.86068216099518
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -15.780711511021446
          powers: {aileron: 1}
        - coefficient: 35.4964550896831
          powers: {alpha: 1, aileron: 1}
        - coefficient: -24.69033626667036
          powers: {alpha: 2, aileron: 1}
        - coefficient: 5.159892110318987
          powers: {alpha: 3, aileron: 1}
        - coefficient: 280.8414481646832
          powers: {beta: 2, aileron: 1}
        - coefficient: -432.2096628333006
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1423.7262991927666
          powers: {beta: 6, aileron: 1}
        - coefficient: 2872.0947940633746
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -1930.6959033181286
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 432.62361020298596
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 164.79479786051877
          powers: {alpha: 2, beta: 2, aileron: 1}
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
      name: CX_aileron+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -4.374358230362919
          powers: {aileron: 1}
        - coefficient: -13.648692214463681
          powers: {alpha: 1, aileron: 1}
        - coefficient: 24.18810030159196
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.09065789268150003
          powers: {beta: 4, aileron: 1}
        - coefficient: -3.240769237290102
          powers: {beta: 2, aileron: 1}
        - coefficient: -13.70913667069563
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.00043822297248939445
          powers: {aileron: 1}
        - coefficient: 3.9713585576051935
          powers: {beta: 2, aileron: 1}
        - coefficient: -4.610237780013106
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 510.0702614222829
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -128.24729758725869
          powers: {alpha: 1, aileron: 1}
        - coefficient: 60.1677289063994
          powers: {alpha: 2, aileron: 1}
        - coefficient: -4485.893480359492
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.023489486088915823
          powers: {beta: 6, aileron: 1}
      - - coefficient: 29.28493950818119
          powers: {aileron: 1}
        - coefficient: 26.432864915654733
          powers: {alpha: 1, aileron: 1}
        - coefficient: -681.6114324376538
          powers: {alpha: 2, aileron: 1}
        - coefficient: 76.24753138040703
          powers: {alpha: 3, aileron: 1}
        - coefficient: -6.557343125909243
          powers: {beta: 2, aileron: 1}
        - coefficient: -124.00606546026488
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1259.4909204337325
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -1797.8684621442312
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -11.900718108661103
          powers: {beta: 4, aileron: 1}
        - coefficient: 94.04107010034855
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -837.7128301406051
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -33.34228083083837
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 25.519339060126878
          powers: {aileron: 1}
        - coefficient: -51.44007560074457
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.04253432171666881
          powers: {beta: 1, aileron: 1}
        - coefficient: 9.81773208893647
          powers: {alpha: 1, aileron: 1}
        - coefficient: -133.81549585218724
          powers: {alpha: 2, aileron: 1}
        - coefficient: -242.94835408047902
          powers: {alpha: 3, aileron: 1}
        - coefficient: 138.3808873696544
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 99.72357489215642
          powers: {beta: 4, aileron: 1}
        - coefficient: -246.19106995512038
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 30.469902063925282
          powers: {aileron: 1}
        - coefficient: 0.05294180933607157
          powers: {beta: 6, aileron: 1}
        - coefficient: -58.03056905792193
          powers: {alpha: 1, aileron: 1}
        - coefficient: -13.116605920687899
          powers: {beta: 2, aileron: 1}
        - coefficient: 23.927202747221482
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 20.178012563812658
          powers: {beta: 4, aileron: 1}
        - coefficient: -37.58175902819573
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 13.305659000267307
          powers: {aileron: 1}
        - coefficient: -30.374598801820127
          powers: {alpha: 1, aileron: 1}
        - coefficient: 14.82222323002853
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.042999048236043814
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.244467444081481
          powers: {beta: 4, aileron: 1}
      - - coefficient: 17.583212836132912
          powers: {aileron: 1}
        - coefficient: -45.97216119284688
          powers: {alpha: 1, aileron: 1}
        - coefficient: 30.51590222598366
          powers: {alpha: 2, aileron: 1}
        - coefficient: -8.915783573878715
          powers: {beta: 4, aileron: 1}
        - coefficient: 4.712724317337594
          powers: {beta: 2, aileron: 1}
        - coefficient: -6.771681758152949
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 12.637877294034297
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -13.390432457186039
          powers: {aileron: 1}
        - coefficient: 19.660603031441887
          powers: {alpha: 1, aileron: 1}
        - coefficient: 2.5950946907560497
          powers: {alpha: 2, aileron: 1}
        - coefficient: -22.09764884167644
          powers: {beta: 2, aileron: 1}
        - coefficient: 152.4732256451348
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -250.60873316146157
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 120.30533059153545
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 25.413938108882128
          powers: {beta: 4, aileron: 1}
        - coefficient: -232.01897979999617
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 410.8572786671075
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -204.79147111444274
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -9.022880485135413
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 388.7182118911495
          powers: {beta: 2, aileron: 1}
        - coefficient: -1046.5244418242153
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 911.4905809975596
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -256.1693054742761
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 22.85783160064731
          powers: {aileron: 1}
        - coefficient: -38.38604882909498
          powers: {alpha: 1, aileron: 1}
        - coefficient: 16.11987424655439
          powers: {alpha: 2, aileron: 1}
        - coefficient: -518.9176157718824
          powers: {beta: 4, aileron: 1}
        - coefficient: 1488.231951044904
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1368.3342763500864
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 404.99589302262297
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 6.057329777835342
          powers: {beta: 1, aileron: 1}
        - coefficient: -10.489886547923543
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 4.514757187531102
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -1.1571736836183528
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.9294033018765242
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 155.95380662625433
          powers: {beta: 4, aileron: 1}
        - coefficient: -279.80536070954696
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 120.83912684960926
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 15.758553529017181
          powers: {aileron: 1}
        - coefficient: -35.46999323438279
          powers: {alpha: 1, aileron: 1}
        - coefficient: 24.68534736522923
          powers: {alpha: 2, aileron: 1}
        - coefficient: -5.16176957997757
          powers: {alpha: 3, aileron: 1}
        - coefficient: -280.65301096209913
          powers: {beta: 2, aileron: 1}
        - coefficient: 431.95472821801314
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1423.4883522894238
          powers: {beta: 6, aileron: 1}
        - coefficient: -2871.882774591795
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 1930.7553006672363
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -432.687332358981
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -164.7085889464694
          powers: {alpha: 2, beta: 2, aileron: 1}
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
      name: CX_aileron+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -1.8457142570836336
          powers: {aileron: 1}
        - coefficient: -21.941717267390683
          powers: {alpha: 1, aileron: 1}
        - coefficient: -72.62830730958152
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.0014679349007986002
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.40860754875482924
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2.7154531563474142
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1.7270520517760357
          powers: {beta: 2, aileron: 1}
        - coefficient: 6.91612276410356
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 3.3707925850878278
          powers: {aileron: 1}
        - coefficient: 17.366393448251035
          powers: {alpha: 1, aileron: 1}
        - coefficient: -6.52332597910613
          powers: {beta: 2, aileron: 1}
        - coefficient: -39.57275515497167
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -457.7155724977547
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 213.1684322775295
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1150.3854409614062
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.574002210190078
          powers: {beta: 6, aileron: 1}
      - - coefficient: -14.774444051101773
          powers: {aileron: 1}
        - coefficient: -1.7887478672471389
          powers: {alpha: 1, aileron: 1}
        - coefficient: 373.98714122539235
          powers: {alpha: 2, aileron: 1}
        - coefficient: -517.4714874618153
          powers: {alpha: 3, aileron: 1}
        - coefficient: 41.78198594920885
          powers: {beta: 2, aileron: 1}
        - coefficient: -174.77771011184169
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -52.58379755546069
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 941.1322777161831
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.20825904909514914
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.0442241004784618
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 14.335880546775043
          powers: {beta: 6, aileron: 1}
        - coefficient: -144.29216466885978
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 784.1159780297335
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: -11.6382624642488
          powers: {aileron: 1}
        - coefficient: -2.453129251367366
          powers: {beta: 2, aileron: 1}
        - coefficient: -51.492528791056955
          powers: {beta: 6, aileron: 1}
        - coefficient: 106.55229786971279
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 8.312822797554224
          powers: {alpha: 1, aileron: 1}
        - coefficient: 105.31162128710048
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.44577512042346207
          powers: {beta: 4, aileron: 1}
        - coefficient: -151.3819793798088
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.3869194990131805
          powers: {aileron: 1}
        - coefficient: 0.00869719796394713
          powers: {beta: 2, aileron: 1}
      - - coefficient: 6.055168253569631
          powers: {aileron: 1}
        - coefficient: -12.728561751921845
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.0434348192379786
          powers: {beta: 2, aileron: 1}
        - coefficient: -12.575846855252799
          powers: {alpha: 2, aileron: 1}
        - coefficient: 30.37827906376799
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -17.429901387120772
          powers: {aileron: 1}
        - coefficient: 43.60690290225873
          powers: {alpha: 1, aileron: 1}
        - coefficient: -27.710859644996127
          powers: {alpha: 2, aileron: 1}
        - coefficient: -2.3698101169750885
          powers: {beta: 2, aileron: 1}
        - coefficient: 5.4443711960914305
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.016731809782206983
          powers: {beta: 1, aileron: 1}
        - coefficient: -8.30050822920562
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 3.7506271197330303
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 4.067634420194702
          powers: {aileron: 1}
        - coefficient: 1.2698538651244393
          powers: {alpha: 1, aileron: 1}
        - coefficient: -15.879041484242313
          powers: {alpha: 2, aileron: 1}
        - coefficient: 6.004513024503732
          powers: {beta: 2, aileron: 1}
        - coefficient: -73.0451740239031
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 136.888648380746
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -69.8214769892133
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -11.553849290892233
          powers: {beta: 4, aileron: 1}
        - coefficient: 138.7372897255821
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -260.6434367027932
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 133.59522236334837
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 10.61846017731057
          powers: {alpha: 3, aileron: 1}
        - coefficient: 3.4986142761885
          powers: {beta: 6, aileron: 1}
        - coefficient: -6.949113275135519
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 3.4776539003903006
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.021306793407677535
          powers: {beta: 1, aileron: 1}
      - - coefficient: -373.68534860850934
          powers: {beta: 2, aileron: 1}
        - coefficient: 1009.103289732968
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -891.7861611271325
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.834647545829292
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.003988456229388
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 520.897523968878
          powers: {beta: 4, aileron: 1}
        - coefficient: -1468.527789402627
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1346.8497812867652
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -403.1747629385679
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 257.90061970867697
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -17.466558409656518
          powers: {aileron: 1}
        - coefficient: 29.279219175407203
          powers: {alpha: 1, aileron: 1}
        - coefficient: -12.286722141362588
          powers: {alpha: 2, aileron: 1}
        - coefficient: -2.1951825460645567
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -17.682207143399395
          powers: {beta: 2, aileron: 1}
        - coefficient: -12.854501765054351
          powers: {aileron: 1}
        - coefficient: -374.0346001081813
          powers: {beta: 4, aileron: 1}
        - coefficient: 30.660569765996485
          powers: {alpha: 1, aileron: 1}
        - coefficient: -23.546917266281007
          powers: {alpha: 2, aileron: 1}
        - coefficient: 207.08371880700892
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 604.7075831850264
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -244.60956660601516
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 5.827507893342135
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.7976220739600676
          powers: {beta: 1, aileron: 1}
        - coefficient: -299.2705284041333
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 115.78178866140084
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.6824279211046232
          powers: {alpha: 1, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: polynomial
      name: CX_rudder-30
      terms:
      - coefficient: 0.05048808171659216
        powers: {rudder: 1}
      - coefficient: -0.042373140845896044
        powers: {alpha: 1, rudder: 1}
      - coefficient: -7.4206280384715475
        powers: {alpha: 3, beta: 5, rudder: 1}
      - coefficient: -7.331761720663973
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -3.6560222521295533
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: 1.40597595216399
        powers: {alpha: 2, beta: 4, rudder: 1}
      - coefficient: 3.572833776690031
        powers: {alpha: 5, beta: 6, rudder: 1}
      - coefficient: 6.9993091418273705
        powers: {alpha: 3, beta: 6, rudder: 1}
      - coefficient: -5.875864370383634
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: 6.299965111559851
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 0.36154854589676816
        powers: {alpha: 1, beta: 2, rudder: 1}
      - coefficient: 20.07563127009242
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -0.01636776018558162
        powers: {beta: 2, rudder: 1}
      - coefficient: -9.81741992806106
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 0.06209001789021509
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -1.261962208148932
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 11.589031435989062
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 9.991428439589226
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 1.1439484472955483
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: 3.93785454536478
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 2.645505444883226
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -1.4589791903245892
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -9.355368197104864
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: 0.0314754705204079
        powers: {beta: 1, rudder: 1}
      - coefficient: 0.14949643549873504
        powers: {alpha: 1, beta: 3, rudder: 1}
      - coefficient: 13.50325028427559
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: -19.469757571514034
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -9.65659125158823
        powers: {alpha: 4, beta: 6, rudder: 1}
      - coefficient: -5.306232464879535
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: -0.9493102800744151
        powers: {alpha: 1, beta: 6, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.023799944345377216]
      scale: 1.0
    - kind: blended
      name: CX_rudder-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.04196282787851715
          powers: {rudder: 1}
      - - coefficient: -0.03186618475476709
          powers: {rudder: 1}
        - coefficient: 0.05483400220753684
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.07956214647386528
          powers: {rudder: 1}
      - - coefficient: -0.009204120099629646
          powers: {rudder: 1}
        - coefficient: 0.061188649676046834
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.1666873586839584
          powers: {rudder: 1}
        - coefficient: -0.11084630637720087
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.31938984154920635
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.024362432361580245
          powers: {rudder: 1}
        - coefficient: -0.0944678123702429
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.012566498424698805
          powers: {rudder: 1}
        - coefficient: -0.046302053664056174
          powers: {beta: 2, rudder: 1}
      - - coefficient: 3.521244222787053
          powers: {beta: 2, rudder: 1}
        - coefficient: -7.292308373269196
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 3.027220981219589
          powers: {beta: 3, rudder: 1}
        - coefficient: -6.236037774824163
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.11420419831531245
          powers: {rudder: 1}
        - coefficient: 0.12737151833313165
          powers: {alpha: 1, rudder: 1}
        - coefficient: 3.650643799474535
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 3.2498985389508546
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.04886270353420367
          powers: {beta: 1, rudder: 1}
      - - coefficient: 498.90221928125544
          powers: {beta: 2, rudder: 1}
        - coefficient: -1337.9578704280555
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1191.607436035573
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -352.1587546902305
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -576.4237404584521
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.21604621731440038
          powers: {beta: 3, rudder: 1}
        - coefficient: 1570.6562687499038
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -1419.1289006870038
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -111.52305200141078
          powers: {beta: 1, rudder: 1}
        - coefficient: 292.4651863584037
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -255.26485570447323
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 74.09548007515079
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 425.0726023259088
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -112.19612792215047
          powers: {beta: 5, rudder: 1}
        - coefficient: 298.507661907361
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -265.5428314226434
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 78.49291735717392
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: -405.2922990073775
          powers: {beta: 2, rudder: 1}
        - coefficient: 645.8035120265812
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -258.73248457203977
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 617.8955422560249
          powers: {beta: 4, rudder: 1}
        - coefficient: -979.8053499746887
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 390.71744439046864
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 24.974519997951816
          powers: {beta: 1, rudder: 1}
        - coefficient: -46.463480077911775
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 20.5720953999643
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -9.57671641050151
          powers: {beta: 5, rudder: 1}
        - coefficient: 6.277171333735734
          powers: {beta: 3, rudder: 1}
        - coefficient: 15.515042043470332
          powers: {rudder: 1}
        - coefficient: -20.3795464595269
          powers: {alpha: 1, rudder: 1}
        - coefficient: 6.613010144512506
          powers: {alpha: 2, rudder: 1}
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
      name: CX_rudder+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.0421437422130795
          powers: {rudder: 1}
      - - coefficient: 0.031381247415709045
          powers: {rudder: 1}
        - coefficient: 0.056458648469401705
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.08091562075153616
          powers: {rudder: 1}
      - - coefficient: 0.008354525691381141
          powers: {rudder: 1}
        - coefficient: 0.061880758898046076
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.16833865003723747
          powers: {rudder: 1}
        - coefficient: 0.11088251504494319
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.3226670929251606
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.024412349754709326
          powers: {rudder: 1}
        - coefficient: 0.09445362492479265
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.01255664504220909
          powers: {rudder: 1}
        - coefficient: 0.04629938312232289
          powers: {beta: 2, rudder: 1}
      - - coefficient: -3.5177601398942078
          powers: {beta: 2, rudder: 1}
        - coefficient: 7.28460588668516
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 3.0272081926095313
          powers: {beta: 3, rudder: 1}
        - coefficient: -6.236009505337464
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.11426738668024149
          powers: {rudder: 1}
        - coefficient: -0.12743643035776978
          powers: {alpha: 1, rudder: 1}
        - coefficient: -3.6463946150761455
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 3.249882896859841
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.048862721577652195
          powers: {beta: 1, rudder: 1}
      - - coefficient: -498.91443010447904
          powers: {beta: 2, rudder: 1}
        - coefficient: 1337.986256987371
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -1191.6293541367554
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 352.16437225146854
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 576.4055027674139
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.21604630804419678
          powers: {beta: 3, rudder: 1}
        - coefficient: -1570.6124913561962
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 1419.093848111367
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -111.52317294483306
          powers: {beta: 1, rudder: 1}
        - coefficient: 292.4655013250097
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -255.26512842451132
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 74.09555859301557
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -425.06323937153326
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -112.19561132434664
          powers: {beta: 5, rudder: 1}
        - coefficient: 298.50637265262776
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -265.5417604803428
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 78.49262121926205
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: 405.294517934013
          powers: {beta: 2, rudder: 1}
        - coefficient: -645.8065844826488
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 258.7335477843319
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -617.8963583497186
          powers: {beta: 4, rudder: 1}
        - coefficient: 979.8064377616914
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -390.7178068574034
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 24.974479961758213
          powers: {beta: 1, rudder: 1}
        - coefficient: -46.463424893990094
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 20.572076373756435
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -9.576716262479778
          powers: {beta: 5, rudder: 1}
        - coefficient: 6.277171317571108
          powers: {beta: 3, rudder: 1}
        - coefficient: -15.514999512824579
          powers: {rudder: 1}
        - coefficient: 20.379486240923757
          powers: {alpha: 1, rudder: 1}
        - coefficient: -6.612988850162483
          powers: {alpha: 2, rudder: 1}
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
      name: CX_rudder+30
      terms:
      - coefficient: -0.05016115817893123
        powers: {rudder: 1}
      - coefficient: 0.04192186015488979
        powers: {alpha: 1, rudder: 1}
      - coefficient: 7.571881399755702
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -7.336653991154804
        powers: {alpha: 3, beta: 5, rudder: 1}
      - coefficient: -3.6040547431462016
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -1.739037913124721
        powers: {alpha: 2, beta: 4, rudder: 1}
      - coefficient: -0.4680010967976498
        powers: {alpha: 7, beta: 6, rudder: 1}
      - coefficient: -4.654455906640821
        powers: {alpha: 3, beta: 6, rudder: 1}
      - coefficient: 6.811771535812409
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: -6.559017965567778
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -0.329762488860003
        powers: {alpha: 1, beta: 2, rudder: 1}
      - coefficient: -20.892018410427436
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 0.03569368723297378
        powers: {beta: 4, rudder: 1}
      - coefficient: -9.676665006215384
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 0.06091941979924366
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -1.25368716391626
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 11.445400636465621
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -11.198658335524147
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 1.1370190962477726
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: 3.875333028110168
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 2.623442095742684
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -1.4442329067262634
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -9.25317742376274
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: 0.031542541395471226
        powers: {beta: 1, rudder: 1}
      - coefficient: 0.14714910834255257
        powers: {alpha: 1, beta: 3, rudder: 1}
      - coefficient: 13.339299959971695
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: 20.289020066142445
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 4.317312825068311
        powers: {alpha: 4, beta: 6, rudder: 1}
      - coefficient: 5.8832618233626555
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 0.8258101715877277
        powers: {alpha: 1, beta: 6, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.023799944345377216, 0.49979883125292157]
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
      name: CY_aileron-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.031252049931551174
          powers: {aileron: 1}
        - coefficient: -0.31265703505298803
          powers: {alpha: 1, aileron: 1}
        - coefficient: 4.32112525338547
          powers: {beta: 5, aileron: 1}
        - coefficient: 12.014994018211517
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -4.430159770199089
          powers: {beta: 5, aileron: 1}
        - coefficient: 29.848975183796124
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -387.5114078090218
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 4.222348377024207
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.06135283120432894
          powers: {aileron: 1}
      - - coefficient: -0.8107313871829503
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.013116307096939265
          powers: {aileron: 1}
        - coefficient: 7.671646910137353
          powers: {beta: 1, aileron: 1}
        - coefficient: -125.2569536097335
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 639.0914763955726
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1381.4602938144676
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.06838878365252155
          powers: {aileron: 1}
        - coefficient: -2.842482597856699
          powers: {beta: 5, aileron: 1}
        - coefficient: 55.64272240569114
          powers: {beta: 1, aileron: 1}
        - coefficient: -104.2228463509091
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -206.6888032692134
          powers: {beta: 3, aileron: 1}
        - coefficient: 828.407604458828
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -836.1225444037968
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 13.884733366870659
          powers: {beta: 1, aileron: 1}
        - coefficient: -21.721814925816854
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.016695363017117385
          powers: {aileron: 1}
        - coefficient: 363.97866801669875
          powers: {beta: 5, aileron: 1}
        - coefficient: -1442.2836613044221
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1440.025613611682
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 121.52461628020968
          powers: {beta: 3, aileron: 1}
        - coefficient: -495.62085044267394
          powers: {beta: 5, aileron: 1}
        - coefficient: 430.0117138200079
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1281.5020437489175
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1302.9145076786156
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.036136878787981705
          powers: {aileron: 1}
        - coefficient: 23.08365510129937
          powers: {beta: 1, aileron: 1}
        - coefficient: -60.51245862376558
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 40.86367366667345
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 555.6426386729338
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2014.3017515344523
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1409.8522621374268
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -194.8575344895495
          powers: {beta: 1, aileron: 1}
        - coefficient: 522.8119522679234
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -445.61147948993244
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 116.42222466193273
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 518.8795178809066
          powers: {beta: 3, aileron: 1}
        - coefficient: -1689.2556193049545
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1727.6402146197868
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 107.37198143183637
          powers: {beta: 5, aileron: 1}
        - coefficient: -560.5464349977841
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -357.38953520262237
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.18050142079343573
          powers: {aileron: 1}
        - coefficient: 0.16079531882326567
          powers: {alpha: 1, aileron: 1}
        - coefficient: 500.52980216281753
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -245.214049210724
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 1700.6735379087027
          powers: {beta: 1, aileron: 1}
        - coefficient: -3933.8658166886958
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 2950.842991302508
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -705.9867043123461
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -4527.44519296714
          powers: {beta: 3, aileron: 1}
        - coefficient: 11168.287541574928
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -9140.107983992393
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2473.487835799034
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 3.237527770602906
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.17590094379007
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.030473232389339
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2390.9695932297427
          powers: {beta: 5, aileron: 1}
        - coefficient: -6245.394276252226
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 5490.754398914364
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1614.7221464013155
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -0.20693250301212837
          powers: {beta: 2, aileron: 1}
        - coefficient: 3125.370049345869
          powers: {beta: 1, aileron: 1}
        - coefficient: -7749.653782306634
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 6349.9492043582895
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -11885.267000200654
          powers: {beta: 3, aileron: 1}
        - coefficient: 28718.560094870903
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 10657.017384192244
          powers: {beta: 5, aileron: 1}
        - coefficient: -25453.143485727236
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 20435.803762349864
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -5504.996689703577
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -23223.16342369189
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1715.629512990557
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 6273.998143691699
          powers: {alpha: 3, beta: 3, aileron: 1}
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
      name: CY_aileron-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -15.164831265204235
          powers: {beta: 5, aileron: 1}
        - coefficient: -60.08558965232726
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 12.721234305724844
          powers: {beta: 5, aileron: 1}
        - coefficient: -135.1383462360861
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1091.2614370353551
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.7871989461811295
          powers: {beta: 3, aileron: 1}
        - coefficient: 5.960971507232904
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -11.823776070870734
          powers: {beta: 5, aileron: 1}
      - - coefficient: 0.02656485249013661
          powers: {beta: 3, aileron: 1}
      - - coefficient: 1.144522647576549
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.641145878748098
          powers: {beta: 3, aileron: 1}
        - coefficient: -11.278810200642212
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.8231664352019077
          powers: {beta: 5, aileron: 1}
        - coefficient: 18.140615086501104
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -298.9875236060535
          powers: {beta: 1, aileron: 1}
        - coefficient: 1767.5018516551147
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3573.002374359803
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 2467.0650201386384
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -203.38618852400225
          powers: {beta: 3, aileron: 1}
        - coefficient: 976.5807234584673
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1520.1567782674215
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 745.400307928781
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.03907428503034908
          powers: {aileron: 1}
      - - coefficient: -9.841283131539356
          powers: {beta: 1, aileron: 1}
        - coefficient: -490.2242784759889
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1228.079598302311
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -751.3436109389521
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -116.71366567648276
          powers: {beta: 3, aileron: 1}
        - coefficient: -3.1309078589730412
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 757.2431427306791
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -739.7139773373445
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.04427292251045367
          powers: {aileron: 1}
        - coefficient: 716.9468052965935
          powers: {beta: 5, aileron: 1}
        - coefficient: -1976.8819142284535
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1369.3874607717657
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 211.2233481869595
          powers: {beta: 1, aileron: 1}
        - coefficient: -682.8234329927469
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 766.8141732265444
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -295.5564347840439
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -145.560592428053
          powers: {beta: 3, aileron: 1}
        - coefficient: 1500.9555388404692
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2667.253216425597
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1334.6929177516072
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.027859872182408842
          powers: {aileron: 1}
        - coefficient: -1032.2740694634876
          powers: {beta: 5, aileron: 1}
        - coefficient: 2209.1543250718246
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1210.0634024114247
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -3029.589833006304
          powers: {beta: 1, aileron: 1}
        - coefficient: 7176.556816216318
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 7970.794452627594
          powers: {beta: 3, aileron: 1}
        - coefficient: -20481.782769468224
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -7.9688647791263785
          powers: {beta: 2, aileron: 1}
        - coefficient: 12.739705780967345
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -5.0143381077727085
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -4359.758756784579
          powers: {beta: 5, aileron: 1}
        - coefficient: -5480.658236048725
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1316.5678262938668
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 12541.918766182984
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -11638.88038253435
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 3456.3222204860035
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 17182.504675349715
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -4652.330347038166
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -3534.9680224766844
          powers: {beta: 1, aileron: 1}
        - coefficient: 5226.509161640301
          powers: {beta: 3, aileron: 1}
        - coefficient: -15021.770436901112
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3255.0983947381205
          powers: {beta: 5, aileron: 1}
        - coefficient: -5132.828587868442
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1954.867754654323
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 9209.534021868956
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -7800.623013589956
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 2136.1465696445275
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 13872.621754696109
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.41526243092887
          powers: {beta: 2, aileron: 1}
        - coefficient: -4102.959445449081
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
      name: CY_aileron+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 15.1648307325026
          powers: {beta: 5, aileron: 1}
        - coefficient: 60.08558623111925
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -12.721233840501457
          powers: {beta: 5, aileron: 1}
        - coefficient: 135.13833934657004
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1091.261408138327
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.7871989405176247
          powers: {beta: 3, aileron: 1}
        - coefficient: -5.960971149243533
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 11.823776063012991
          powers: {beta: 5, aileron: 1}
      - - coefficient: -0.02656508201565107
          powers: {beta: 3, aileron: 1}
      - - coefficient: -1.1445225833003738
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.6411418022795314
          powers: {beta: 3, aileron: 1}
        - coefficient: 11.278796268633014
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.823166205867105
          powers: {beta: 5, aileron: 1}
        - coefficient: -18.140614562655234
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 298.9874890498944
          powers: {beta: 1, aileron: 1}
        - coefficient: -1767.5016319104195
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 3573.0018963792104
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -2467.0646618521205
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 203.3863457009332
          powers: {beta: 3, aileron: 1}
        - coefficient: -976.5814986322362
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1520.1580918128334
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -745.4010752081858
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.039074285026892426
          powers: {aileron: 1}
      - - coefficient: 9.841026205090245
          powers: {beta: 1, aileron: 1}
        - coefficient: 490.22519299536094
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1228.0806962267193
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 751.3440554568672
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 116.71375097905158
          powers: {beta: 3, aileron: 1}
        - coefficient: 3.13062545646804
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -757.2428263774673
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 739.7138573070347
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.044272922518796214
          powers: {aileron: 1}
        - coefficient: -716.946805988554
          powers: {beta: 5, aileron: 1}
        - coefficient: 1976.8819160780931
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1369.3874619992725
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -211.22336124989664
          powers: {beta: 1, aileron: 1}
        - coefficient: 682.8234653297663
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -766.8141994673135
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 295.55644169425426
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 145.56059828842908
          powers: {beta: 3, aileron: 1}
        - coefficient: -1500.9555529125091
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2667.2532267727825
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1334.6929198569874
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.027859872154899414
          powers: {aileron: 1}
        - coefficient: 1032.2740679648787
          powers: {beta: 5, aileron: 1}
        - coefficient: -2209.1543217001836
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1210.0634005187205
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 3029.5898395383865
          powers: {beta: 1, aileron: 1}
        - coefficient: -7176.556831733181
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -7970.794470692297
          powers: {beta: 3, aileron: 1}
        - coefficient: 20481.782812274774
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -7.968864649083212
          powers: {beta: 2, aileron: 1}
        - coefficient: 12.739705562795347
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -5.0143380165879705
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 4359.758776681793
          powers: {beta: 5, aileron: 1}
        - coefficient: 5480.658248320338
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1316.5678295241066
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -12541.918814036406
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 11638.88042088092
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -3456.3222307250207
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -17182.50470911496
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4652.330355902747
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 3534.9680074575303
          powers: {beta: 1, aileron: 1}
        - coefficient: -5226.509146213559
          powers: {beta: 3, aileron: 1}
        - coefficient: 15021.770403997158
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -3255.098392848463
          powers: {beta: 5, aileron: 1}
        - coefficient: 5132.82858523588
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1954.8677537372887
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -9209.533990127162
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 7800.622991236854
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -2136.1465643992688
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -13872.621731306228
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.41526243063272966
          powers: {beta: 2, aileron: 1}
        - coefficient: 4102.959439907807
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
      name: CY_aileron+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.03125204993192948
          powers: {aileron: 1}
        - coefficient: -0.31265703505907627
          powers: {alpha: 1, aileron: 1}
        - coefficient: -4.321123396706578
          powers: {beta: 5, aileron: 1}
        - coefficient: -12.014982912054863
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 4.430157958783775
          powers: {beta: 5, aileron: 1}
        - coefficient: -29.84895623812302
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 387.51125684577187
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -4.222346408595052
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.061352831203176576
          powers: {aileron: 1}
      - - coefficient: 0.8107301089166962
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.013116307094521744
          powers: {aileron: 1}
        - coefficient: -7.671646289570047
          powers: {beta: 1, aileron: 1}
        - coefficient: 125.25694359465228
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -639.0914253440794
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1381.4602010978654
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.06838878364930892
          powers: {aileron: 1}
        - coefficient: 2.842484919461676
          powers: {beta: 5, aileron: 1}
        - coefficient: -55.64272128880526
          powers: {beta: 1, aileron: 1}
        - coefficient: 104.222845247892
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 206.68878894841788
          powers: {beta: 3, aileron: 1}
        - coefficient: -828.4075350447624
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 836.1224584719841
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -13.884735116458314
          powers: {beta: 1, aileron: 1}
        - coefficient: 21.721818134147934
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.016695363021131684
          powers: {aileron: 1}
        - coefficient: -363.9787821855439
          powers: {beta: 5, aileron: 1}
        - coefficient: 1442.284084438322
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1440.026013470172
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -121.52400429320369
          powers: {beta: 3, aileron: 1}
        - coefficient: 495.62091551708386
          powers: {beta: 5, aileron: 1}
        - coefficient: -430.0117120453188
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1281.502352531505
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1302.914767771755
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.03613687878051649
          powers: {aileron: 1}
        - coefficient: -23.083667268817738
          powers: {beta: 1, aileron: 1}
        - coefficient: 60.51249070864365
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -40.863695017547904
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -555.6449782379028
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2014.30476066054
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1409.8535643264986
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 194.85755814859613
          powers: {beta: 1, aileron: 1}
        - coefficient: -522.8120185642969
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 445.6115414661042
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -116.42224398374283
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -518.8794174690557
          powers: {beta: 3, aileron: 1}
        - coefficient: 1689.255355659882
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1727.6399837673143
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -107.37211936449144
          powers: {beta: 5, aileron: 1}
        - coefficient: 560.5463676161327
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 357.38990369511447
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.18050142111612322
          powers: {aileron: 1}
        - coefficient: 0.16079531918360984
          powers: {alpha: 1, aileron: 1}
        - coefficient: -500.5301301236645
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 245.21414640700635
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -1700.6735409706826
          powers: {beta: 1, aileron: 1}
        - coefficient: 3933.865824426672
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -2950.842997827124
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 705.9867061482748
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 4527.44519939507
          powers: {beta: 3, aileron: 1}
        - coefficient: -11168.287558617189
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 9140.107999048232
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2473.487840231518
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 3.2375276649756475
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.175900766894407
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.030473158575183
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2390.9695986003794
          powers: {beta: 5, aileron: 1}
        - coefficient: 6245.394290940666
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -5490.754412263001
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1614.722150434481
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -0.2069325027774726
          powers: {beta: 2, aileron: 1}
        - coefficient: -3125.3700508829183
          powers: {beta: 1, aileron: 1}
        - coefficient: 7749.653784373372
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -6349.949205007065
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 11885.267009785182
          powers: {beta: 3, aileron: 1}
        - coefficient: -28718.560108677448
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -10657.017397878595
          powers: {beta: 5, aileron: 1}
        - coefficient: 25453.143506393175
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -20435.803771207382
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 5504.996690472749
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 23223.163428977783
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1715.6295129591729
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -6273.998143914544
          powers: {alpha: 3, beta: 3, aileron: 1}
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
      name: CY_rudder-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.19857673064905268
          powers: {rudder: 1}
        - coefficient: -0.13697835511215375
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.2218386878062474
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.20991026609694574
          powers: {rudder: 1}
        - coefficient: -0.1441413666958789
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.1315496534614007
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.17680487753870808
          powers: {rudder: 1}
        - coefficient: -0.1251453967262896
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.3632810942270411
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.5547123578264489
          powers: {rudder: 1}
        - coefficient: -0.06726008267299359
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.5860814640377996
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.02803238865262448
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.9682394885920815
          powers: {rudder: 1}
        - coefficient: -1.9554924511236074
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.24582616380051836
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.8823913922000096
          powers: {rudder: 1}
        - coefficient: -1.3522335888534334
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 1.0002147397404064
          powers: {rudder: 1}
        - coefficient: -1.2917075575137087
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.065680894249205
          powers: {beta: 6, rudder: 1}
        - coefficient: 1.5920137265254846
          powers: {alpha: 1, beta: 6, rudder: 1}
      - - coefficient: 10.873366466167107
          powers: {rudder: 1}
        - coefficient: -22.60528312826535
          powers: {alpha: 1, rudder: 1}
        - coefficient: 11.766126541885294
          powers: {alpha: 2, rudder: 1}
        - coefficient: 12.131254517932911
          powers: {beta: 1, rudder: 1}
        - coefficient: -11.892837965149218
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -17.26405651867365
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 17.335345090024962
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 3.448018802541988
          powers: {beta: 4, rudder: 1}
        - coefficient: -3.324429376461635
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 18.221899313974053
          powers: {beta: 3, rudder: 1}
        - coefficient: -243.5430753028642
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 473.0866876597715
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -250.18679329917364
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -118.63178479719633
          powers: {beta: 5, rudder: 1}
        - coefficient: 613.1788851518065
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -930.1767132865102
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 439.07696427236283
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -11.614861760685855
          powers: {beta: 2, rudder: 1}
        - coefficient: 23.382780095702255
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -11.757605551705035
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 60.36091873851931
          powers: {rudder: 1}
        - coefficient: -168.39841992098152
          powers: {alpha: 1, rudder: 1}
        - coefficient: 154.9057453920173
          powers: {alpha: 2, rudder: 1}
        - coefficient: -46.98714944393694
          powers: {alpha: 3, rudder: 1}
        - coefficient: -221.5721050974011
          powers: {beta: 2, rudder: 1}
        - coefficient: 618.0231629718776
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -569.8791590878052
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 173.61072256480537
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -11.046040596621722
          powers: {beta: 1, rudder: 1}
        - coefficient: 69.32884817823644
          powers: {beta: 3, rudder: 1}
        - coefficient: -93.18345700981452
          powers: {beta: 5, rudder: 1}
        - coefficient: 10.466653965183875
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -62.97501297524276
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 83.46064490759393
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -52.30185447477821
          powers: {rudder: 1}
        - coefficient: 85.08144459955925
          powers: {alpha: 1, rudder: 1}
        - coefficient: -34.54550088618688
          powers: {alpha: 2, rudder: 1}
        - coefficient: 149.7928622483486
          powers: {beta: 2, rudder: 1}
        - coefficient: -247.63935556950122
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 101.99156571161058
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -42.071973286061386
          powers: {beta: 1, rudder: 1}
        - coefficient: 116.6976690873461
          powers: {beta: 3, rudder: 1}
        - coefficient: -59.15851505012994
          powers: {beta: 5, rudder: 1}
        - coefficient: 60.122681564312586
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -5.159878423851015
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 33.16969464340286
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -96.00611757201303
          powers: {alpha: 1, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.023799944345377216]
      scale: 1.0
    - kind: blended
      name: CY_rudder-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.11764112689755826
          powers: {rudder: 1}
        - coefficient: -0.21289262999526615
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.12427969842853001
          powers: {rudder: 1}
        - coefficient: -0.44455504001511575
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.13471182551509409
          powers: {rudder: 1}
        - coefficient: -1.0506576256376459
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.07263187947578507
          powers: {rudder: 1}
        - coefficient: -0.3976027800429387
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.09972009883215828
          powers: {rudder: 1}
        - coefficient: -0.4355548490768475
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.6459910271937418
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.04349992493741833
          powers: {rudder: 1}
      - - coefficient: 0.15741091372729898
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.04669783851484817
          powers: {rudder: 1}
        - coefficient: 0.14959780509049617
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.5944021008124019
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -61.63336413332045
          powers: {beta: 1, rudder: 1}
        - coefficient: 281.91034944121924
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -434.0444124736701
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 224.74806698479352
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -146.17124751398933
          powers: {beta: 1, rudder: 1}
        - coefficient: 325.26932754973586
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -182.00662006198462
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 245.2527931004672
          powers: {beta: 3, rudder: 1}
        - coefficient: -627.2967618863921
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 394.8375200986571
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -51.459569839872245
          powers: {beta: 5, rudder: 1}
        - coefficient: 34.440539523654884
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 225.035420019716
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -1.0938710126071327
          powers: {rudder: 1}
        - coefficient: 1.8384096890343662
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.7442225305873434
          powers: {alpha: 2, rudder: 1}
        - coefficient: 85.26992400142848
          powers: {beta: 2, rudder: 1}
        - coefficient: -188.41278920995114
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 104.72164000173605
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -139.65142531703665
          powers: {beta: 4, rudder: 1}
        - coefficient: 309.89727967184734
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -173.04192884714254
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -223.65605932088926
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: -174.86569076541537
          powers: {rudder: 1}
        - coefficient: 450.29142203864916
          powers: {alpha: 1, rudder: 1}
        - coefficient: -386.02141346096704
          powers: {alpha: 2, rudder: 1}
        - coefficient: 110.08205645020566
          powers: {alpha: 3, rudder: 1}
        - coefficient: -4198.774310348413
          powers: {beta: 3, rudder: 1}
        - coefficient: 11155.024242877502
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -10027.152441859676
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 3058.11089399354
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 523.5415410847489
          powers: {beta: 1, rudder: 1}
        - coefficient: -1210.9378198616735
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 955.7230862643714
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 4627.276171753488
          powers: {beta: 5, rudder: 1}
        - coefficient: 410.3422333471064
          powers: {beta: 2, rudder: 1}
        - coefficient: -1120.8185335185185
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1013.7992560366838
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -303.7948805251361
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -262.7912818432074
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -12644.229326523373
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 11666.918723834555
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -3641.140334036581
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: 121.02311068635714
          powers: {rudder: 1}
        - coefficient: -199.68762837963985
          powers: {alpha: 1, rudder: 1}
        - coefficient: 82.47783805466854
          powers: {alpha: 2, rudder: 1}
        - coefficient: -1883.9433211201156
          powers: {beta: 3, rudder: 1}
        - coefficient: 287.9560372838083
          powers: {beta: 1, rudder: 1}
        - coefficient: -424.6181287308369
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 2462.525438079699
          powers: {beta: 5, rudder: 1}
        - coefficient: 151.60116007853125
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 2475.3183698783932
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -765.0122759416644
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 61.53397556007203
          powers: {beta: 2, rudder: 1}
        - coefficient: -45.99922188904389
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -3276.239105361709
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 1035.308408690896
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
    - kind: blended
      name: CY_rudder+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.11764112693722346
          powers: {rudder: 1}
        - coefficient: -0.21289262999527667
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.1242796983391542
          powers: {rudder: 1}
        - coefficient: -0.44455504001510837
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.13471182573140694
          powers: {rudder: 1}
        - coefficient: 1.0506576257274511
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.07263187913230548
          powers: {rudder: 1}
        - coefficient: 0.39760277982352465
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.09972009927164682
          powers: {rudder: 1}
        - coefficient: 0.4355548492705085
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.6459910266190306
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.0434999242230115
          powers: {rudder: 1}
      - - coefficient: -0.1574108776932203
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.046697818944272905
          powers: {rudder: 1}
        - coefficient: 0.1495977760467304
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.5944020458495005
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 61.63336438797697
          powers: {beta: 1, rudder: 1}
        - coefficient: -281.91035067052553
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 434.04441443109226
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -224.748068015249
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 146.17124779566325
          powers: {beta: 1, rudder: 1}
        - coefficient: -325.2693281338009
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 182.00662036754565
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -245.25279263608442
          powers: {beta: 3, rudder: 1}
        - coefficient: 627.2967610034406
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -394.83751968839067
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 51.45957566537997
          powers: {beta: 5, rudder: 1}
        - coefficient: -34.44055823308691
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -225.03540015777298
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -1.0938704495304792
          powers: {rudder: 1}
        - coefficient: 1.8384084591864247
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.7442218569093426
          powers: {alpha: 2, rudder: 1}
        - coefficient: 85.26992552358601
          powers: {beta: 2, rudder: 1}
        - coefficient: -188.41279269682175
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 104.72164199793477
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -139.65142556397524
          powers: {beta: 4, rudder: 1}
        - coefficient: 309.89728019363935
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -173.04192912145092
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 223.65605235902913
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: -174.86570149003728
          powers: {rudder: 1}
        - coefficient: 450.29144888629634
          powers: {alpha: 1, rudder: 1}
        - coefficient: -386.02143588337515
          powers: {alpha: 2, rudder: 1}
        - coefficient: 110.08206269743876
          powers: {alpha: 3, rudder: 1}
        - coefficient: 4198.7743202287975
          powers: {beta: 3, rudder: 1}
        - coefficient: -11155.024266435777
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 10027.152460426461
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -3058.1108988232145
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -523.5415447793163
          powers: {beta: 1, rudder: 1}
        - coefficient: 1210.9378289540425
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -955.7230937148387
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -4627.276191781346
          powers: {beta: 5, rudder: 1}
        - coefficient: 410.342191753212
          powers: {beta: 2, rudder: 1}
        - coefficient: -1120.8184309099495
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1013.7991716901691
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -303.7948574225858
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 262.7912838756425
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 12644.229374863198
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -11666.918762480023
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 3641.140344261866
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: 121.02310791619131
          powers: {rudder: 1}
        - coefficient: -199.68762457145306
          powers: {alpha: 1, rudder: 1}
        - coefficient: 82.47783674558839
          powers: {alpha: 2, rudder: 1}
        - coefficient: 1883.9433099592432
          powers: {beta: 3, rudder: 1}
        - coefficient: -287.9560366124181
          powers: {beta: 1, rudder: 1}
        - coefficient: 424.6181277717042
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -2462.5254211999463
          powers: {beta: 5, rudder: 1}
        - coefficient: -151.60115973662337
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -2475.318354231683
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 765.0122704605993
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 61.53397528663768
          powers: {beta: 2, rudder: 1}
        - coefficient: -45.999221703085404
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 3276.2390816738734
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1035.3084003852236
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
      name: CY_rudder+30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.1985767306494817
          powers: {rudder: 1}
        - coefficient: 0.13697835511225873
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.22183868780622912
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.20991026609574415
          powers: {rudder: 1}
        - coefficient: 0.1441413666956467
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.13154965346143777
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.1768048775443367
          powers: {rudder: 1}
        - coefficient: 0.12514539672682715
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.36328109422697163
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.5547123577895284
          powers: {rudder: 1}
        - coefficient: 0.06726008267223632
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.5860814638934786
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.02803238865271127
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.9682394885463355
          powers: {rudder: 1}
        - coefficient: -1.9554924510438776
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.24582616380231267
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.88239139224834
          powers: {rudder: 1}
        - coefficient: -1.3522335889465804
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 1.0002147398305674
          powers: {rudder: 1}
        - coefficient: -1.2917075576344959
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.065680893839784
          powers: {beta: 6, rudder: 1}
        - coefficient: 1.5920137258505471
          powers: {alpha: 1, beta: 6, rudder: 1}
      - - coefficient: 10.873366465003102
          powers: {rudder: 1}
        - coefficient: -22.605283125384727
          powers: {alpha: 1, rudder: 1}
        - coefficient: 11.766126540121428
          powers: {alpha: 2, rudder: 1}
        - coefficient: -12.131254054271071
          powers: {beta: 1, rudder: 1}
        - coefficient: 11.892836441717446
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 17.26405818191312
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -17.335345693510185
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 3.4480188032380292
          powers: {beta: 4, rudder: 1}
        - coefficient: -3.324429377163026
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -18.221901273098176
          powers: {beta: 3, rudder: 1}
        - coefficient: 243.54308177655017
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -473.0866947666259
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 250.18679589162926
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 118.63178613967767
          powers: {beta: 5, rudder: 1}
        - coefficient: -613.1788896361095
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 930.1767182597058
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -439.0769661038962
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -11.614861745782619
          powers: {beta: 2, rudder: 1}
        - coefficient: 23.382780061315216
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -11.757605531899435
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 60.36091883058727
          powers: {rudder: 1}
        - coefficient: -168.3984201541576
          powers: {alpha: 1, rudder: 1}
        - coefficient: 154.90574558892055
          powers: {alpha: 2, rudder: 1}
        - coefficient: -46.98714949937426
          powers: {alpha: 3, rudder: 1}
        - coefficient: -221.57210555534465
          powers: {beta: 2, rudder: 1}
        - coefficient: 618.0231641091584
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -569.8791600292557
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 173.61072282457366
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 11.046040602984883
          powers: {beta: 1, rudder: 1}
        - coefficient: -69.32884820886913
          powers: {beta: 3, rudder: 1}
        - coefficient: 93.18345703297445
          powers: {beta: 5, rudder: 1}
        - coefficient: -10.466653970261026
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 62.97501299973596
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -83.46064492599278
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -52.30185444594806
          powers: {rudder: 1}
        - coefficient: 85.08144455991072
          powers: {alpha: 1, rudder: 1}
        - coefficient: -34.54550087255261
          powers: {alpha: 2, rudder: 1}
        - coefficient: 149.7928622090489
          powers: {beta: 2, rudder: 1}
        - coefficient: -247.63935551700095
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 101.991565694077
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 42.07197329035204
          powers: {beta: 1, rudder: 1}
        - coefficient: -116.69766910941767
          powers: {beta: 3, rudder: 1}
        - coefficient: 59.158514794638535
          powers: {beta: 5, rudder: 1}
        - coefficient: -60.12268118932987
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 5.159878286753177
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -33.16969464636705
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 96.00611758727229
          powers: {alpha: 1, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.023799944345377216, 0.49979883125292157]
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
      name: CZ_aileron-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.14839251384424415
          powers: {aileron: 1}
        - coefficient: 1.7619608726506948
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.018272405253939108
          powers: {aileron: 1}
        - coefficient: -1.0288013644456409
          powers: {beta: 2, aileron: 1}
        - coefficient: 21.09052914657984
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -140.7564674141574
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 609.6904747704272
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -0.11148688925467314
          powers: {aileron: 1}
      - - coefficient: -5.844792382824052
          powers: {beta: 2, aileron: 1}
        - coefficient: 19.713760042881596
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.4159684355852
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.3395738625816262
          powers: {aileron: 1}
        - coefficient: 0.7691924462182039
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.4301015898656094
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.627929942165103
          powers: {beta: 2, aileron: 1}
        - coefficient: -13.285083974582166
          powers: {aileron: 1}
        - coefficient: 33.23467329936076
          powers: {alpha: 1, aileron: 1}
        - coefficient: -20.99013384595692
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -60.877351363525726
          powers: {beta: 1, aileron: 1}
        - coefficient: 195.9299318296215
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -210.1855367066166
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 75.10850335172684
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.6607534641947836
          powers: {beta: 6, aileron: 1}
        - coefficient: -9.926878457419782
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 12.273699516496348
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 43.156185737534535
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.008290951125341757
          powers: {aileron: 1}
        - coefficient: -169.6040849940698
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 222.0687119171344
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -95.87713752340862
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -178.93649114990887
          powers: {beta: 4, aileron: 1}
        - coefficient: 607.7961749056293
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -680.8749591068276
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 252.77711804943326
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -438.9871497648697
          powers: {beta: 4, aileron: 1}
        - coefficient: 1180.474652690118
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1038.6394986145085
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 290.8018171049352
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -5.8688342642682825
          powers: {beta: 2, aileron: 1}
        - coefficient: 9.322119007137637
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.37467150251839093
          powers: {aileron: 1}
        - coefficient: -0.4309022942258385
          powers: {alpha: 1, aileron: 1}
        - coefficient: -4.086200163282805
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.7199000469605297
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 5.099283221671396
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.76140667211493
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -23.049496761444157
          powers: {beta: 1, aileron: 1}
        - coefficient: 30.01075825193747
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -8.871497744614864
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 12.29948512421184
          powers: {beta: 3, aileron: 1}
        - coefficient: -13.889251512455274
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -116.89736294446358
          powers: {aileron: 1}
        - coefficient: 236.57553682436486
          powers: {alpha: 1, aileron: 1}
        - coefficient: -54.07759352876084
          powers: {beta: 2, aileron: 1}
        - coefficient: 438.80660220560907
          powers: {beta: 4, aileron: 1}
        - coefficient: -580.9855143628812
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 180.77737779429617
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -159.67691099231033
          powers: {alpha: 2, aileron: 1}
        - coefficient: 43.22769516967809
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 35.88512932761487
          powers: {alpha: 3, aileron: 1}
        - coefficient: 8.471766581202617
          powers: {beta: 5, aileron: 1}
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
      name: CZ_aileron-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.11444785546660492
          powers: {aileron: 1}
      - - coefficient: 0.08410107015327084
          powers: {aileron: 1}
      - - coefficient: 0.3330688670037136
          powers: {aileron: 1}
      - - coefficient: 0.22085211111666112
          powers: {aileron: 1}
      - - coefficient: -0.22630661578612926
          powers: {aileron: 1}
      - - coefficient: 8.037070459922559
          powers: {aileron: 1}
        - coefficient: -35.181579644769734
          powers: {alpha: 1, aileron: 1}
        - coefficient: 58.639536749838676
          powers: {alpha: 2, aileron: 1}
        - coefficient: -39.094037058693054
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 7.061549033865377
          powers: {aileron: 1}
        - coefficient: -9.575446748877463
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 1961.7568525004674
          powers: {beta: 6, aileron: 1}
        - coefficient: -6358.99116542434
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 6849.892034302692
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -2453.728470900201
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 27.807498465240307
          powers: {aileron: 1}
        - coefficient: -55.01395348563207
          powers: {alpha: 1, aileron: 1}
        - coefficient: 26.81436865831906
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -22.300039308861944
          powers: {beta: 4, aileron: 1}
        - coefficient: 32.29659147358542
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1.105395001796681
          powers: {aileron: 1}
        - coefficient: 0.8541247062368234
          powers: {alpha: 1, aileron: 1}
        - coefficient: 55.695003923871646
          powers: {beta: 2, aileron: 1}
        - coefficient: -29.340413258129676
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -81.20874261367858
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 52.975375260165954
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 6.209832461857888
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.813121300717615
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -9.099996331912966
          powers: {beta: 3, aileron: 1}
        - coefficient: 8.521621704460003
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -1358.5010931754798
          powers: {beta: 4, aileron: 1}
        - coefficient: 2258.287554685243
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1137.9977251575158
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 163.09612052761088
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -10.463817923234492
          powers: {beta: 5, aileron: 1}
        - coefficient: 2.6835363935722536
          powers: {beta: 1, aileron: 1}
        - coefficient: 34.41925452157526
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.7798894297602319
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3.187883001384828
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -5.154559209507205
          powers: {beta: 2, aileron: 1}
        - coefficient: -55.07010195297866
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 26.534708514049143
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1.190428047552713
          powers: {aileron: 1}
        - coefficient: 1.0090533361867349
          powers: {alpha: 1, aileron: 1}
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
      name: CZ_aileron+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.11444785546065053
          powers: {aileron: 1}
      - - coefficient: -0.0841010701681496
          powers: {aileron: 1}
      - - coefficient: -0.33306886696063037
          powers: {aileron: 1}
      - - coefficient: -0.22085211121631831
          powers: {aileron: 1}
      - - coefficient: 0.22630661618755912
          powers: {aileron: 1}
      - - coefficient: -8.037070516838794
          powers: {aileron: 1}
        - coefficient: 35.1815799442407
          powers: {alpha: 1, aileron: 1}
        - coefficient: -58.63953728152261
          powers: {alpha: 2, aileron: 1}
        - coefficient: 39.0940373773318
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -7.061549036352084
          powers: {aileron: 1}
        - coefficient: 9.575446751835814
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -1961.7568527822339
          powers: {beta: 6, aileron: 1}
        - coefficient: 6358.9911663507255
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -6849.892035311677
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 2453.7284712640694
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -27.80749846819502
          powers: {aileron: 1}
        - coefficient: 55.01395349160175
          powers: {alpha: 1, aileron: 1}
        - coefficient: -26.814368661355065
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 22.30003929571867
          powers: {beta: 4, aileron: 1}
        - coefficient: -32.29659146200689
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1.1053950019467882
          powers: {aileron: 1}
        - coefficient: -0.8541247063560738
          powers: {alpha: 1, aileron: 1}
        - coefficient: -55.69500365345701
          powers: {beta: 2, aileron: 1}
        - coefficient: 29.340412627153746
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 81.20874309983952
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -52.97537538373391
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 6.209832432765364
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.813121275192589
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -9.09999631184655
          powers: {beta: 3, aileron: 1}
        - coefficient: 8.52162168688493
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 1358.5010773629676
          powers: {beta: 4, aileron: 1}
        - coefficient: -2258.287521442364
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1137.9977018677016
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -163.09611509008045
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -10.463817923420365
          powers: {beta: 5, aileron: 1}
        - coefficient: 2.6835332888449397
          powers: {beta: 1, aileron: 1}
        - coefficient: 34.41925640897962
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.7798937942501774
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3.187884534154551
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 5.154559209411803
          powers: {beta: 2, aileron: 1}
        - coefficient: -55.07010459749855
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 26.53470943981297
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1.1904280474989373
          powers: {aileron: 1}
        - coefficient: -1.0090533361476237
          powers: {alpha: 1, aileron: 1}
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
      name: CZ_aileron+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.14839251385340121
          powers: {aileron: 1}
        - coefficient: -1.7619608788066103
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.018272405234990727
          powers: {aileron: 1}
        - coefficient: 1.0288013692639204
          powers: {beta: 2, aileron: 1}
        - coefficient: -21.09052926719154
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 140.75646871504134
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -609.6904816320127
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 0.11148688928365658
          powers: {aileron: 1}
      - - coefficient: 5.844792419902285
          powers: {beta: 2, aileron: 1}
        - coefficient: -19.713760166684192
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.41596844387683973
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.33957385555785613
          powers: {aileron: 1}
        - coefficient: -0.7691924310036585
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.4301015952550166
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.627929931167974
          powers: {beta: 2, aileron: 1}
        - coefficient: 13.28508386931378
          powers: {aileron: 1}
        - coefficient: -33.23467303172029
          powers: {alpha: 1, aileron: 1}
        - coefficient: 20.990133676058583
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -60.87735382665647
          powers: {beta: 1, aileron: 1}
        - coefficient: 195.92993990708487
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -210.18554551108096
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 75.10850654212979
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1.6607546951766872
          powers: {beta: 6, aileron: 1}
        - coefficient: 9.926875852942873
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -12.273698145701887
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -43.1562151508048
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.008290951340595145
          powers: {aileron: 1}
        - coefficient: 169.60418001056783
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -222.06881400576898
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 95.87717400735792
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 178.93650832251672
          powers: {beta: 4, aileron: 1}
        - coefficient: -607.7962298637597
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 680.8750172686531
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -252.77713838988893
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 438.98714292686924
          powers: {beta: 4, aileron: 1}
        - coefficient: -1180.4746413836415
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1038.6394941076467
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -290.80181723666277
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 5.8688339870389905
          powers: {beta: 2, aileron: 1}
        - coefficient: -9.322118787299386
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.3746715047978926
          powers: {aileron: 1}
        - coefficient: 0.4309022961644822
          powers: {alpha: 1, aileron: 1}
        - coefficient: -4.086200204716178
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.719900080627721
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 5.099283225028793
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.761406675052683
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -23.04949759331592
          powers: {beta: 1, aileron: 1}
        - coefficient: 30.010759404023258
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -8.871498143348443
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 12.299485146237759
          powers: {beta: 3, aileron: 1}
        - coefficient: -13.889251527740353
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 116.89736299402001
          powers: {aileron: 1}
        - coefficient: -236.57553704722136
          powers: {alpha: 1, aileron: 1}
        - coefficient: 54.0775933868166
          powers: {beta: 2, aileron: 1}
        - coefficient: -438.80659347949484
          powers: {beta: 4, aileron: 1}
        - coefficient: 580.9855025497345
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -180.77737379701955
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 159.67691123190838
          powers: {alpha: 2, aileron: 1}
        - coefficient: -43.227695072091166
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -35.885129403094474
          powers: {alpha: 3, aileron: 1}
        - coefficient: 8.471766580935801
          powers: {beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.015866629563584814, 0.3331992208352811]
      scale: 1.0
    - kind: polynomial
      name: CZ_rudder-30
      terms:
      - coefficient: 0.21021616134339116
        powers: {alpha: 4, beta: 6, rudder: 1}
      - coefficient: 0.6264945137951798
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 0.1407736155832266
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -0.6394322350613315
        powers: {alpha: 7, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.023799944345377216]
      scale: 1.0
    - kind: blended
      name: CZ_rudder-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.023822581820148618
          powers: {rudder: 1}
        - coefficient: 2.020428118519993
          powers: {alpha: 1, rudder: 1}
        - coefficient: 24.01774476719627
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.6236468771477711
          powers: {beta: 5, rudder: 1}
        - coefficient: -9.707070799934463
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 0.4251249961701563
          powers: {rudder: 1}
        - coefficient: -4.804118152806236
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 1.3826424535555546
          powers: {rudder: 1}
      - - coefficient: -20.094530989296246
          powers: {rudder: 1}
        - coefficient: 90.42072650081023
          powers: {alpha: 1, rudder: 1}
        - coefficient: -106.58108765929896
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 4.335297855558563
          powers: {rudder: 1}
        - coefficient: -6.433855807865798
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.13129488671804612
          powers: {rudder: 1}
      - - coefficient: -0.132333803553816
          powers: {rudder: 1}
      - - coefficient: -107.37123379375335
          powers: {rudder: 1}
        - coefficient: 260.9558717966724
          powers: {alpha: 1, rudder: 1}
        - coefficient: -211.12304030400813
          powers: {alpha: 2, rudder: 1}
        - coefficient: 56.68046287681927
          powers: {alpha: 3, rudder: 1}
        - coefficient: 43.015966683016636
          powers: {beta: 6, rudder: 1}
        - coefficient: -40.77834129540116
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -1254.897166703993
          powers: {beta: 3, rudder: 1}
        - coefficient: 3170.922316460263
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -2710.11345840773
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 204.98669031533262
          powers: {beta: 1, rudder: 1}
        - coefficient: -521.7539699350484
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 448.2759880667734
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 1695.9099542888919
          powers: {beta: 5, rudder: 1}
        - coefficient: -4223.296612898354
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 3555.3211332026003
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 787.8511685809714
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -130.65909856892628
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -1018.2724722192885
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 445.93028340594606
          powers: {beta: 2, rudder: 1}
        - coefficient: -1155.000192993564
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 992.0463194737355
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -282.0830858534338
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 2.6982622943869585
          powers: {rudder: 1}
        - coefficient: 1.1384182026371081
          powers: {alpha: 1, rudder: 1}
        - coefficient: -2.8321533447625424
          powers: {alpha: 2, rudder: 1}
        - coefficient: -6.9211654347150455
          powers: {beta: 4, rudder: 1}
        - coefficient: 3.3031624035923253
          powers: {beta: 2, rudder: 1}
        - coefficient: -144.94494326857105
          powers: {beta: 3, rudder: 1}
        - coefficient: 27.90788885432113
          powers: {beta: 1, rudder: 1}
        - coefficient: 135.190124208898
          powers: {beta: 5, rudder: 1}
        - coefficient: 121.60648966044883
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -22.781935569480883
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -118.37906019596068
          powers: {alpha: 1, beta: 5, rudder: 1}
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
      name: CZ_rudder+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.023822580760525524
          powers: {rudder: 1}
        - coefficient: -2.0204281488940983
          powers: {alpha: 1, rudder: 1}
        - coefficient: -24.01774499610351
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.6236468771477716
          powers: {beta: 5, rudder: 1}
        - coefficient: -9.707070799934462
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -0.42512499081706956
          powers: {rudder: 1}
        - coefficient: 4.804118084659181
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -1.3826424291621484
          powers: {rudder: 1}
      - - coefficient: 20.09453059854861
          powers: {rudder: 1}
        - coefficient: -90.42072468819381
          powers: {alpha: 1, rudder: 1}
        - coefficient: 106.58108544940514
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -4.3352977509650685
          powers: {rudder: 1}
        - coefficient: 6.433855653868743
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.13129488888233654
          powers: {rudder: 1}
      - - coefficient: 0.13233380040295994
          powers: {rudder: 1}
      - - coefficient: 107.37123725728496
          powers: {rudder: 1}
        - coefficient: -260.95588147924076
          powers: {alpha: 1, rudder: 1}
        - coefficient: 211.12304930179687
          powers: {alpha: 2, rudder: 1}
        - coefficient: -56.68046565535002
          powers: {alpha: 3, rudder: 1}
        - coefficient: -43.01596669910318
          powers: {beta: 6, rudder: 1}
        - coefficient: 40.778341308815754
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -1254.8968707537945
          powers: {beta: 3, rudder: 1}
        - coefficient: 3170.9215552698215
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -2710.1128073313944
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 204.98659938326557
          powers: {beta: 1, rudder: 1}
        - coefficient: -521.7537362341083
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 448.27578832521544
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 1695.9097648314828
          powers: {beta: 5, rudder: 1}
        - coefficient: -4223.296124545395
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 3555.320714591437
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 787.8509833746483
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -130.65904179311443
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -1018.2723528859945
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -445.93014310778244
          powers: {beta: 2, rudder: 1}
        - coefficient: 1154.9998376874282
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -992.0460203745665
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 282.08300215684716
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -2.6982556998512766
          powers: {rudder: 1}
        - coefficient: -1.1384272518380885
          powers: {alpha: 1, rudder: 1}
        - coefficient: 2.832156447936501
          powers: {alpha: 2, rudder: 1}
        - coefficient: 6.921165434402936
          powers: {beta: 4, rudder: 1}
        - coefficient: -3.3031623676886923
          powers: {beta: 2, rudder: 1}
        - coefficient: -144.94493881470524
          powers: {beta: 3, rudder: 1}
        - coefficient: 27.90788751741437
          powers: {beta: 1, rudder: 1}
        - coefficient: 135.19012117708354
          powers: {beta: 5, rudder: 1}
        - coefficient: 121.60648662373578
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -22.78193465808823
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -118.37905812809605
          powers: {alpha: 1, beta: 5, rudder: 1}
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
      name: CZ_rudder+30
      terms:
      - coefficient: -0.2102161613433913
        powers: {alpha: 4, beta: 6, rudder: 1}
      - coefficient: 0.6264945137951796
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 0.1407736155832265
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -0.6394322350613312
        powers: {alpha: 7, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.023799944345377216, 0.49979883125292157]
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
      - - coefficient: 0.49688121141931835
          powers: {beta: 1}
        - coefficient: 0.0637727173649649
          powers: {beta: 3}
        - coefficient: 1.8769236991354004
          powers: {alpha: 1, beta: 1}
      - - coefficient: 0.14739630808774026
          powers: {beta: 1}
        - coefficient: 4.516136832328136
          powers: {beta: 3}
        - coefficient: 56.478132327802626
          powers: {alpha: 1, beta: 3}
        - coefficient: 23.113889869722794
          powers: {alpha: 1, beta: 1}
        - coefficient: 44.83849205082034
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.7359728390040372
          powers: {beta: 5}
        - coefficient: -25.55339972173267
          powers: {alpha: 1, beta: 5}
        - coefficient: -99.30071747029483
          powers: {alpha: 2, beta: 5}
        - coefficient: 282.3358793078583
          powers: {alpha: 2, beta: 3}
        - coefficient: 974.9769268407116
          powers: {alpha: 3, beta: 1}
        - coefficient: 300.7477977679412
          powers: {alpha: 3, beta: 5}
      - - coefficient: -6.43533343310243
          powers: {beta: 1}
        - coefficient: -12.196180109779387
          powers: {alpha: 1, beta: 1}
        - coefficient: -34.978267217230425
          powers: {beta: 3}
        - coefficient: 87.69719363484285
          powers: {alpha: 1, beta: 3}
        - coefficient: 139.56710922543897
          powers: {alpha: 2, beta: 1}
        - coefficient: 13.692583854627763
          powers: {beta: 5}
        - coefficient: -30.52003395435175
          powers: {alpha: 1, beta: 5}
        - coefficient: -508.7504927444525
          powers: {alpha: 2, beta: 5}
        - coefficient: 706.5786013955199
          powers: {alpha: 2, beta: 3}
        - coefficient: 184.45318470217063
          powers: {alpha: 3, beta: 1}
        - coefficient: -3571.644561886477
          powers: {alpha: 3, beta: 3}
        - coefficient: 1542.2045269803018
          powers: {alpha: 3, beta: 5}
        - coefficient: -4.048731814512516e-14
          powers: {beta: 4}
        - coefficient: 7.921469795215367e-14
          powers: {beta: 6}
      - - coefficient: -5.707311905722161
          powers: {beta: 1}
        - coefficient: 9.855526900597908
          powers: {beta: 5}
        - coefficient: -5.261649226330106
          powers: {alpha: 1, beta: 1}
        - coefficient: 5.217012996157296
          powers: {alpha: 2, beta: 1}
        - coefficient: 8.189795884209632
          powers: {beta: 3}
        - coefficient: 41.70066106786426
          powers: {alpha: 1, beta: 3}
        - coefficient: -4.872150628442047
          powers: {alpha: 1, beta: 5}
        - coefficient: -121.2856332742312
          powers: {alpha: 2, beta: 5}
        - coefficient: -103.44603646878573
          powers: {alpha: 3, beta: 5}
        - coefficient: 108.79840364677146
          powers: {alpha: 3, beta: 1}
        - coefficient: 131.590186596573
          powers: {alpha: 2, beta: 3}
        - coefficient: -541.2033167859826
          powers: {alpha: 3, beta: 3}
        - coefficient: -3.392181064995302e-14
          powers: {beta: 4}
        - coefficient: 1.5780394806277558e-14
          powers: {beta: 2}
      - - coefficient: -9.43033355484399
          powers: {beta: 3}
        - coefficient: -2.4569289631801796
          powers: {beta: 1}
        - coefficient: -2.484037703550635
          powers: {alpha: 1, beta: 1}
        - coefficient: 13.998464038605345
          powers: {alpha: 2, beta: 1}
        - coefficient: 26.841583710986207
          powers: {beta: 5}
        - coefficient: -49.72287595922834
          powers: {alpha: 1, beta: 5}
        - coefficient: 39.06531856148371
          powers: {alpha: 2, beta: 5}
        - coefficient: -104.28088161782804
          powers: {alpha: 3, beta: 5}
        - coefficient: -1.4196482104308703
          powers: {alpha: 3, beta: 1}
        - coefficient: 44.125280731463015
          powers: {alpha: 1, beta: 3}
        - coefficient: -43.969507497383525
          powers: {alpha: 2, beta: 3}
        - coefficient: -2.936207827515322
          powers: {alpha: 3, beta: 3}
      - - coefficient: -2.300665211548905
          powers: {beta: 1}
        - coefficient: 6.594013525987446
          powers: {alpha: 1, beta: 1}
        - coefficient: -2.373564134182481
          powers: {beta: 3}
        - coefficient: -10.143532897988326
          powers: {alpha: 1, beta: 3}
        - coefficient: 23.604453878030927
          powers: {beta: 5}
        - coefficient: -6.2927546073635146
          powers: {alpha: 2, beta: 1}
        - coefficient: 1.7034505522851955
          powers: {alpha: 3, beta: 1}
        - coefficient: -16.18153139989971
          powers: {alpha: 1, beta: 5}
        - coefficient: -99.81203710136363
          powers: {alpha: 2, beta: 5}
        - coefficient: 111.76032689857284
          powers: {alpha: 3, beta: 5}
        - coefficient: 49.43769539767954
          powers: {alpha: 2, beta: 3}
        - coefficient: -44.757214407912855
          powers: {alpha: 3, beta: 3}
      - - coefficient: 0.9617622343971759
          powers: {beta: 1}
        - coefficient: -2.5277970490366464
          powers: {alpha: 1, beta: 1}
        - coefficient: -1.3448935751589157
          powers: {beta: 3}
        - coefficient: 3.520770300513169
          powers: {alpha: 1, beta: 3}
        - coefficient: 1.293136200217751
          powers: {alpha: 2, beta: 1}
        - coefficient: -2.2295333486278306
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.6142748701451927
          powers: {beta: 5}
        - coefficient: 0.6379816884755198
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.1703173551311135
          powers: {alpha: 3, beta: 1}
      - - coefficient: -0.1350804329020371
          powers: {beta: 1}
        - coefficient: -0.027948103881609555
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.13697102892614996
          powers: {beta: 1}
        - coefficient: -0.02884703285630798
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.175786169891603
          powers: {beta: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
    - kind: blended
      name: Cl_aileron-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.8028337307593455
          powers: {aileron: 1}
        - coefficient: -3.463248329824438
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.05358103515008452
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.6734534440183995
          powers: {beta: 1, aileron: 1}
        - coefficient: 16.49976433824087
          powers: {beta: 5, aileron: 1}
        - coefficient: 231.51383941370594
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1335.275781982981
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 3095.567066857745
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 6.800735619295035
          powers: {beta: 3, aileron: 1}
        - coefficient: 140.0014715063155
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1043.9442815458226
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 3309.6331515138645
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -9.743953060339393
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.4562690339257315
          powers: {aileron: 1}
        - coefficient: -12.43064217185386
          powers: {alpha: 1, aileron: 1}
        - coefficient: 58.09976090938799
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.012054101950483178
          powers: {beta: 2, aileron: 1}
        - coefficient: 3.5015881319339397
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.4028334414448667
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 277.75560933071745
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -13.3642342525589
          powers: {beta: 5, aileron: 1}
        - coefficient: 103.2416194472149
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1.1602771077705558
          powers: {beta: 3, aileron: 1}
        - coefficient: 63.22882580468364
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 565.5688616331219
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -427.4072044556998
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.830527403358869
          powers: {aileron: 1}
        - coefficient: 2.2056059049783148
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.061311355479944346
          powers: {beta: 2, aileron: 1}
        - coefficient: -6.022054573284473
          powers: {alpha: 2, aileron: 1}
        - coefficient: -52.743512685645065
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.3289487699525566
          powers: {beta: 5, aileron: 1}
        - coefficient: -56.97208472202796
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -16.96721915357968
          powers: {beta: 1, aileron: 1}
        - coefficient: 81.43550024027891
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 970.5610580317565
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -873.2370036848089
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -34.68639140945024
          powers: {beta: 3, aileron: 1}
        - coefficient: 171.59598868406047
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 53.482563608599754
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 0.6932184876023562
          powers: {aileron: 1}
        - coefficient: 0.01688884954879455
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.007275628369404663
          powers: {beta: 4, aileron: 1}
        - coefficient: -47.718040030095985
          powers: {beta: 5, aileron: 1}
        - coefficient: -135.03090669308463
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1052.969201232611
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -697.9567297115709
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -68.21017043890996
          powers: {beta: 3, aileron: 1}
        - coefficient: 175.77927622092747
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 559.037261154196
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2137.294472208864
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1.4625696963642887
          powers: {alpha: 1, aileron: 1}
        - coefficient: -14.716375526733009
          powers: {alpha: 2, aileron: 1}
        - coefficient: 29.533490544804483
          powers: {alpha: 3, aileron: 1}
        - coefficient: -15.29358301797752
          powers: {beta: 1, aileron: 1}
        - coefficient: 33.609926690738355
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 30.77879631903266
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 0.026124259429678037
          powers: {aileron: 1}
        - coefficient: 0.21118275733776934
          powers: {beta: 2, aileron: 1}
        - coefficient: -15.67748071901935
          powers: {beta: 1, aileron: 1}
        - coefficient: 44.4210683310493
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3.8729793352370665
          powers: {alpha: 1, aileron: 1}
        - coefficient: 8.186121806843568
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.8975356345015221
          powers: {beta: 4, aileron: 1}
        - coefficient: -44.25862719801403
          powers: {beta: 5, aileron: 1}
        - coefficient: 34.299930353067616
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 80.46022551993234
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 7.599166520138343
          powers: {beta: 3, aileron: 1}
        - coefficient: 173.92060042556992
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -357.0978213386422
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -29.064507260404728
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.9924836483430998
          powers: {beta: 6, aileron: 1}
      - - coefficient: -1.6328196740586745
          powers: {aileron: 1}
        - coefficient: 2.8055993082383273
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.6829220913959397
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.9148409263705894
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.3747059774550836
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.19157978914134016
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.9925007615002491
          powers: {beta: 5, aileron: 1}
        - coefficient: -3.9211200220672553
          powers: {beta: 4, aileron: 1}
        - coefficient: -3.968573996692709
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 18.768627739736115
          powers: {beta: 3, aileron: 1}
        - coefficient: -27.281605301080177
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -5.1295662894680945
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 6.929245525392615
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -3.968172385868379
          powers: {aileron: 1}
        - coefficient: 5.374095931016283
          powers: {beta: 3, aileron: 1}
        - coefficient: 9.477714523957763
          powers: {alpha: 1, aileron: 1}
        - coefficient: -7.7552056008147305
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3.716331295309594
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.697462636923557
          powers: {alpha: 2, aileron: 1}
        - coefficient: 5.024862276844624
          powers: {beta: 5, aileron: 1}
        - coefficient: 13.127947488352127
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -61.933928556535264
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 49.949313416444085
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.018530636377931477
          powers: {beta: 1, aileron: 1}
        - coefficient: -4.781748514862714
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 26.207435785062966
          powers: {beta: 4, aileron: 1}
        - coefficient: -120.0482184406009
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 171.30637090421928
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -77.54560344666498
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -9.643168032456666
          powers: {beta: 1, aileron: 1}
        - coefficient: 29.892786729630476
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -29.38724544879974
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 9.055905114173104
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.8266267352343013
          powers: {aileron: 1}
        - coefficient: 56.460827931261655
          powers: {beta: 3, aileron: 1}
        - coefficient: -124.70965235936961
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 71.31499643024648
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4.257756744612343
          powers: {beta: 2, aileron: 1}
        - coefficient: -8.331251533735339
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 4.11971157532303
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 5.726276208820555
          powers: {alpha: 1, aileron: 1}
        - coefficient: -6.013538199273603
          powers: {alpha: 2, aileron: 1}
        - coefficient: 2.0947787531955187
          powers: {alpha: 3, aileron: 1}
        - coefficient: -2.9322864315947843
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -73.83806860325129
          powers: {beta: 5, aileron: 1}
        - coefficient: 154.91014803314584
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -81.13675407449311
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 103.80140929609844
          powers: {beta: 1, aileron: 1}
        - coefficient: -240.2016202775735
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -399.5281139546337
          powers: {beta: 3, aileron: 1}
        - coefficient: 947.9358607533547
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -733.911753416518
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 179.1806558261687
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -42.1893067962901
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2.0094753810411348
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.623698069667536
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.02742863320520104
          powers: {aileron: 1}
        - coefficient: 0.13387393175404966
          powers: {beta: 2, aileron: 1}
        - coefficient: 183.84729316998983
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 366.8736170689683
          powers: {beta: 5, aileron: 1}
        - coefficient: -894.7355607258316
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 713.1921287419253
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -184.80433705936989
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 346.09100071195286
          powers: {beta: 3, aileron: 1}
        - coefficient: -529.1811776724642
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 203.12769474257001
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -75.61029567002731
          powers: {beta: 1, aileron: 1}
        - coefficient: 111.47536495177322
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -396.4479748274693
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.912914288303629
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.1451082986673156
          powers: {aileron: 1}
        - coefficient: -7.780090539581363
          powers: {beta: 6, aileron: 1}
        - coefficient: 3.8946076683367497
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -40.69619951684397
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 612.2773466134056
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -237.9503197666186
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.1393054500162571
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
    - kind: blended
      name: Cl_aileron-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -3.1552894593721588
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.220319550398835
          powers: {aileron: 1}
        - coefficient: -22.98064208549737
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -4.223806930239684
          powers: {alpha: 1, aileron: 1}
        - coefficient: -18.747588825650656
          powers: {alpha: 2, aileron: 1}
        - coefficient: -22.01226704661694
          powers: {beta: 1, aileron: 1}
        - coefficient: -298.97701962095056
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1682.8743421208426
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3974.751607726634
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 1.473304287544842
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.34377579933495434
          powers: {aileron: 1}
        - coefficient: 4.180031951557103
          powers: {alpha: 1, aileron: 1}
        - coefficient: 11.190667610222443
          powers: {beta: 5, aileron: 1}
        - coefficient: 64.02245873163157
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 977.9440209706996
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 17.00614363333772
          powers: {beta: 1, aileron: 1}
        - coefficient: -152.66319095208453
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 6.689199450727205
          powers: {alpha: 2, aileron: 1}
        - coefficient: 346.18525097450635
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -6.227902363103273
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.6580319278553715
          powers: {aileron: 1}
        - coefficient: -2.0143776584843107
          powers: {alpha: 1, aileron: 1}
        - coefficient: 26.374287997364913
          powers: {alpha: 2, aileron: 1}
        - coefficient: 82.55441016809786
          powers: {alpha: 3, aileron: 1}
        - coefficient: 10.774505528038
          powers: {beta: 1, aileron: 1}
        - coefficient: 28.551765835000722
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 162.22303739332034
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -63.84964170327385
          powers: {beta: 5, aileron: 1}
        - coefficient: 160.76874687447608
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 498.48843917286104
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -2134.085005043104
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -572.0671896592327
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1354.766799556979
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 10.433796969759253
          powers: {beta: 1, aileron: 1}
        - coefficient: -50.80323466987326
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 15.516175477638711
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.7716557185123618
          powers: {aileron: 1}
        - coefficient: -4.2974198638989565
          powers: {alpha: 1, aileron: 1}
        - coefficient: 19.03860526515381
          powers: {alpha: 2, aileron: 1}
        - coefficient: -166.35141007375472
          powers: {beta: 3, aileron: 1}
        - coefficient: 812.0006775791044
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1109.6393285552595
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.4491641449994286
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.8025419202053397
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 2.359972948388297
          powers: {beta: 2, aileron: 1}
        - coefficient: -25.97715959219127
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 95.67940390166146
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -119.56131922349999
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.26792199087638086
          powers: {beta: 6, aileron: 1}
      - - coefficient: 1.6495840216791915
          powers: {beta: 3, aileron: 1}
        - coefficient: 75.18141311117546
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -96.87310694429836
          powers: {beta: 5, aileron: 1}
        - coefficient: 365.9856211560848
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.21001509153800832
          powers: {beta: 2, aileron: 1}
        - coefficient: -303.98377689845285
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.2564721345808542
          powers: {aileron: 1}
        - coefficient: -183.20935207373748
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 27.10660750813155
          powers: {beta: 1, aileron: 1}
        - coefficient: -59.36336482471227
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -13.576077621440279
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 69.57002191285808
          powers: {beta: 1, aileron: 1}
        - coefficient: -101.9185917312586
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -241.1843410195897
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 385.7397034783946
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -72.01141572510203
          powers: {beta: 5, aileron: 1}
        - coefficient: 62.85518807536076
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 341.6907262909577
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -424.45754115076465
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.514141464167634
          powers: {aileron: 1}
        - coefficient: -0.08870333827267377
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.4836562508089248
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.05306880219062869
          powers: {beta: 2, aileron: 1}
        - coefficient: 32.542703853980726
          powers: {beta: 3, aileron: 1}
        - coefficient: -33.70405378125867
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -35.16862705712576
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -58.69412245597776
          powers: {beta: 1, aileron: 1}
        - coefficient: 47.84520990695961
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 138.89893906765684
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -134.8240088333605
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 30.51179137938757
          powers: {beta: 2, aileron: 1}
        - coefficient: 96.68588044723565
          powers: {beta: 3, aileron: 1}
        - coefficient: 72.59855585883959
          powers: {beta: 5, aileron: 1}
        - coefficient: -206.45093397454485
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 151.25754649698663
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -214.08349605863512
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 112.91655391516727
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.18959363399855111
          powers: {beta: 6, aileron: 1}
        - coefficient: -120.53813731281409
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 158.77393071037903
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -69.54875328856889
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 3.8151869198449604
          powers: {aileron: 1}
        - coefficient: -9.334779348662357
          powers: {alpha: 1, aileron: 1}
        - coefficient: 5.720640056329405
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 16.330298833315517
          powers: {beta: 1, aileron: 1}
        - coefficient: -51.916202341237714
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 57.6384364137435
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -21.988163749176053
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -45.026416865298835
          powers: {beta: 3, aileron: 1}
        - coefficient: 224.3324532679367
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -313.7329107342535
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 135.27113847938256
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -10.415057898580027
          powers: {beta: 2, aileron: 1}
        - coefficient: 34.58264129276482
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -37.5775855939571
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 13.40797690585145
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 53.46013837989936
          powers: {beta: 5, aileron: 1}
        - coefficient: -311.32772574093764
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 461.4971697815588
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -204.93567643142202
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.0746303355774073
          powers: {aileron: 1}
        - coefficient: 0.07594725849715707
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -93.60118098724772
          powers: {beta: 1, aileron: 1}
        - coefficient: 205.13675752108892
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 145.49308811507538
          powers: {beta: 3, aileron: 1}
        - coefficient: -301.887134106335
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -137.11892913887425
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 2.8679900988490115
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.2779530113332815
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.24300373456916174
          powers: {beta: 2, aileron: 1}
        - coefficient: 24.97759128011075
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -52.876404999181304
          powers: {beta: 5, aileron: 1}
        - coefficient: 125.72863773773055
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -70.29023357907838
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.026158843956912998
          powers: {aileron: 1}
        - coefficient: 171.62863491728922
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -15.376488884006712
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 73.92036208997676
          powers: {beta: 1, aileron: 1}
        - coefficient: -1209.6712121178748
          powers: {beta: 3, aileron: 1}
        - coefficient: 2401.071712825492
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1560.9079903119955
          powers: {beta: 5, aileron: 1}
        - coefficient: -101.23569145731824
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 32.620343758528826
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3175.0157029433612
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2119.1063193378523
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -462.6920821012508
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.18098660410699105
          powers: {aileron: 1}
        - coefficient: 1.3645055780724074
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.16864009038511624
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.364357515779833
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1563.5219791329787
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 334.1030306796586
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
      name: Cl_aileron+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 3.155290095155073
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.22031942431850246
          powers: {aileron: 1}
        - coefficient: 22.980645210077824
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -4.223805990087129
          powers: {alpha: 1, aileron: 1}
        - coefficient: -18.747586725998175
          powers: {alpha: 2, aileron: 1}
        - coefficient: 22.012266592317786
          powers: {beta: 1, aileron: 1}
        - coefficient: 298.9770125544605
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1682.874296199994
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3974.7514811702604
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -1.4733042733572457
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.34377569063297814
          powers: {aileron: 1}
        - coefficient: 4.18003344174778
          powers: {alpha: 1, aileron: 1}
        - coefficient: -11.190669126938037
          powers: {beta: 5, aileron: 1}
        - coefficient: -64.02246454550293
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -977.9441594481381
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -17.006142982896765
          powers: {beta: 1, aileron: 1}
        - coefficient: 152.66319087882994
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 6.689192875541996
          powers: {alpha: 2, aileron: 1}
        - coefficient: 346.18528141899327
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 6.227902250348878
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.6580319089540156
          powers: {aileron: 1}
        - coefficient: -2.0143790298096427
          powers: {alpha: 1, aileron: 1}
        - coefficient: 26.374293515017015
          powers: {alpha: 2, aileron: 1}
        - coefficient: 82.55440087509412
          powers: {alpha: 3, aileron: 1}
        - coefficient: -10.77450815956408
          powers: {beta: 1, aileron: 1}
        - coefficient: -28.55174998369999
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -162.22303625933358
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 63.8496499605621
          powers: {beta: 5, aileron: 1}
        - coefficient: -160.76875581319624
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -498.48861600287495
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2134.0858161930146
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 572.0671043858398
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1354.7668530663698
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -10.433785025842612
          powers: {beta: 1, aileron: 1}
        - coefficient: 50.80320084415787
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -15.516181836477196
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.7716554664475945
          powers: {aileron: 1}
        - coefficient: -4.297420899799416
          powers: {alpha: 1, aileron: 1}
        - coefficient: 19.03860651033616
          powers: {alpha: 2, aileron: 1}
        - coefficient: 166.35141013512234
          powers: {beta: 3, aileron: 1}
        - coefficient: -812.0006819718196
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1109.639338288915
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.44916414501399704
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.802541920251296
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 2.359972945546551
          powers: {beta: 2, aileron: 1}
        - coefficient: -25.97715954899847
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 95.67940369216741
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -119.56131887601319
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.2679219908758782
          powers: {beta: 6, aileron: 1}
      - - coefficient: -1.6495732278969448
          powers: {beta: 3, aileron: 1}
        - coefficient: -75.18146891377756
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 96.87312027977882
          powers: {beta: 5, aileron: 1}
        - coefficient: -365.9856603275971
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.21001508980693653
          powers: {beta: 2, aileron: 1}
        - coefficient: 303.9837998158437
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.2564721418917106
          powers: {aileron: 1}
        - coefficient: 183.20942663067729
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -27.10659019344959
          powers: {beta: 1, aileron: 1}
        - coefficient: 59.363299121655814
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 13.57614587519977
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -69.57003654813259
          powers: {beta: 1, aileron: 1}
        - coefficient: 101.91864615361264
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 241.18427663643735
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -385.73968185212084
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 72.01141512463778
          powers: {beta: 5, aileron: 1}
        - coefficient: -62.855181759463704
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -341.6907180955422
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 424.45750874943707
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.5141415447048274
          powers: {aileron: 1}
        - coefficient: -0.08870360886821696
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.4836560176230735
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.05306880142553393
          powers: {beta: 2, aileron: 1}
        - coefficient: -32.542701418949534
          powers: {beta: 3, aileron: 1}
        - coefficient: 33.70402902585501
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 35.1686625295153
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 58.69413489354152
          powers: {beta: 1, aileron: 1}
        - coefficient: -47.845248669899185
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -138.8989001790416
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 134.82399662322348
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 30.511791460403487
          powers: {beta: 2, aileron: 1}
        - coefficient: -96.6859207375019
          powers: {beta: 3, aileron: 1}
        - coefficient: -72.59850513468336
          powers: {beta: 5, aileron: 1}
        - coefficient: 206.45080512745326
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -151.25746385116906
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 214.08359830729518
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -112.9166194281162
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.1895936339997967
          powers: {beta: 6, aileron: 1}
        - coefficient: -120.53813783272052
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 158.77393171254184
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -69.54875389891681
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 3.8151868747295405
          powers: {aileron: 1}
        - coefficient: -9.334779241584712
          powers: {alpha: 1, aileron: 1}
        - coefficient: 5.7206399923142435
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -16.330302470740666
          powers: {beta: 1, aileron: 1}
        - coefficient: 51.91621203936178
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -57.638445007936575
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 21.988166278749222
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 45.02645091859055
          powers: {beta: 3, aileron: 1}
        - coefficient: -224.3325452314246
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 313.73299354898705
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -135.27116334573853
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -10.415056451048304
          powers: {beta: 2, aileron: 1}
        - coefficient: 34.582637056823955
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -37.577581453593055
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 13.407975554387665
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -53.460182868224905
          powers: {beta: 5, aileron: 1}
        - coefficient: 311.3278461828883
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -461.49727853178115
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 204.9357091790944
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.07463033499334178
          powers: {aileron: 1}
        - coefficient: 0.07594725794413477
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 93.60118129866396
          powers: {beta: 1, aileron: 1}
        - coefficient: -205.13675832534994
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -145.49308775217105
          powers: {beta: 3, aileron: 1}
        - coefficient: 301.88713338348435
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 137.11892983265432
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 2.8679901026510475
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.2779530144997344
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.24300373443541295
          powers: {beta: 2, aileron: 1}
        - coefficient: -24.977591479943715
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 52.876404796526316
          powers: {beta: 5, aileron: 1}
        - coefficient: -125.72863740228358
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 70.29023343981206
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.02615884396018092
          powers: {aileron: 1}
        - coefficient: -171.62863446910117
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 15.376488802708314
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -73.92036182141278
          powers: {beta: 1, aileron: 1}
        - coefficient: 1209.6712119513284
          powers: {beta: 3, aileron: 1}
        - coefficient: -2401.0717132078053
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1560.9079909260465
          powers: {beta: 5, aileron: 1}
        - coefficient: 101.23569108434134
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -32.620343629042615
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3175.015705041113
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2119.106321371483
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 462.6920827073522
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.1809866042130495
          powers: {aileron: 1}
        - coefficient: 1.3645055787449818
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.16864009045871953
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.3643575162422146
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1563.521979911281
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -334.10303097988657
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
      name: Cl_aileron+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.8028337279159738
          powers: {aileron: 1}
        - coefficient: -3.463248319062975
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.05358103515107523
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.6734535082521074
          powers: {beta: 1, aileron: 1}
        - coefficient: -16.499761268241276
          powers: {beta: 5, aileron: 1}
        - coefficient: -231.51379737299334
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1335.2755383625226
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -3095.5664483525834
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -6.800736167314802
          powers: {beta: 3, aileron: 1}
        - coefficient: -140.00148049769692
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1043.9443455665223
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -3309.6333527700963
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 9.743953386521754
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.45626902898821303
          powers: {aileron: 1}
        - coefficient: -12.43064210207222
          powers: {alpha: 1, aileron: 1}
        - coefficient: 58.099761032438295
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.012054101948202873
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.501588289597267
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.402833814822561
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -277.75562138412215
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 13.364232022285217
          powers: {beta: 5, aileron: 1}
        - coefficient: -103.24159688122916
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1.160277588148901
          powers: {beta: 3, aileron: 1}
        - coefficient: -63.22882789931565
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -565.5688677806611
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -427.40720075068765
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.8305274338563984
          powers: {aileron: 1}
        - coefficient: 2.2056054332656605
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.06131135548584542
          powers: {beta: 2, aileron: 1}
        - coefficient: -6.022051081606801
          powers: {alpha: 2, aileron: 1}
        - coefficient: -52.74351603774717
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.32894611971886134
          powers: {beta: 5, aileron: 1}
        - coefficient: 56.97209126514313
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 16.96721999219424
          powers: {beta: 1, aileron: 1}
        - coefficient: -81.43550414256083
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -970.5609956268695
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 873.236825949272
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 34.68639118282012
          powers: {beta: 3, aileron: 1}
        - coefficient: -171.59598564647
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -53.482586019096914
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 0.6932182109958541
          powers: {aileron: 1}
        - coefficient: 0.016888849536283914
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.007275628372618263
          powers: {beta: 4, aileron: 1}
        - coefficient: 47.718037833535
          powers: {beta: 5, aileron: 1}
        - coefficient: 135.030896382736
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1052.9690787493698
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 697.9564493703955
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 68.21017163842454
          powers: {beta: 3, aileron: 1}
        - coefficient: -175.77926817659966
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -559.0373245453492
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2137.2945834193424
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1.4625703620188784
          powers: {alpha: 1, aileron: 1}
        - coefficient: -14.716374098191645
          powers: {alpha: 2, aileron: 1}
        - coefficient: 29.53348474211121
          powers: {alpha: 3, aileron: 1}
        - coefficient: 15.293583306726342
          powers: {beta: 1, aileron: 1}
        - coefficient: -33.60992514177917
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -30.77880570602152
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 0.026124689327563726
          powers: {aileron: 1}
        - coefficient: 0.2111827573631804
          powers: {beta: 2, aileron: 1}
        - coefficient: 15.677483683177996
          powers: {beta: 1, aileron: 1}
        - coefficient: -44.42107855056402
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3.872980706319183
          powers: {alpha: 1, aileron: 1}
        - coefficient: 8.186122968725043
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.8975356345047094
          powers: {beta: 4, aileron: 1}
        - coefficient: 44.258638590672916
          powers: {beta: 5, aileron: 1}
        - coefficient: -34.299960039291896
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -80.46020735547337
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -7.599166201075495
          powers: {beta: 3, aileron: 1}
        - coefficient: -173.92060752725592
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 357.09783408609536
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 29.064516485404614
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.9924836483398585
          powers: {beta: 6, aileron: 1}
      - - coefficient: -1.6328196847520904
          powers: {aileron: 1}
        - coefficient: 2.8055993079040067
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.682922106846181
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.9148408683051662
          powers: {beta: 1, aileron: 1}
        - coefficient: -1.3747059043000958
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.19157978914346505
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.9925005738059623
          powers: {beta: 5, aileron: 1}
        - coefficient: -3.921120022240908
          powers: {beta: 4, aileron: 1}
        - coefficient: 3.9685738677026556
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -18.7686286228811
          powers: {beta: 3, aileron: 1}
        - coefficient: 27.281606626032605
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -5.129566288836719
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 6.929245525870567
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -3.968172397207594
          powers: {aileron: 1}
        - coefficient: -5.374096115171649
          powers: {beta: 3, aileron: 1}
        - coefficient: 9.477714552803544
          powers: {alpha: 1, aileron: 1}
        - coefficient: 7.755205832537167
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3.7163312946947804
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.697462655528044
          powers: {alpha: 2, aileron: 1}
        - coefficient: -5.024873259417784
          powers: {beta: 5, aileron: 1}
        - coefficient: -13.127905834113488
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 61.93387576417455
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -49.94929105608542
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.01853063617669079
          powers: {beta: 1, aileron: 1}
        - coefficient: -4.781748514032532
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 26.207435745773818
          powers: {beta: 4, aileron: 1}
        - coefficient: -120.04821828536485
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 171.30637069999818
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -77.54560335726995
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 9.643167883903294
          powers: {beta: 1, aileron: 1}
        - coefficient: -29.892786290977096
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 29.38724502201491
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -9.055904977771664
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.8266267129526947
          powers: {aileron: 1}
        - coefficient: -56.46082873722171
          powers: {beta: 3, aileron: 1}
        - coefficient: 124.70965455667186
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -71.31499843722789
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4.257756742078612
          powers: {beta: 2, aileron: 1}
        - coefficient: -8.33125152874243
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 4.119711572854499
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 5.726276145131417
          powers: {alpha: 1, aileron: 1}
        - coefficient: -6.01353813848644
          powers: {alpha: 2, aileron: 1}
        - coefficient: 2.0947787338282384
          powers: {alpha: 3, aileron: 1}
        - coefficient: 2.932287047620282
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 73.8380683545572
          powers: {beta: 5, aileron: 1}
        - coefficient: -154.91014755394238
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 81.13675383967366
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -103.8014090284522
          powers: {beta: 1, aileron: 1}
        - coefficient: 240.20161963682884
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 399.52811346935795
          powers: {beta: 3, aileron: 1}
        - coefficient: -947.9358596710833
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 733.9117526269083
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -179.18065531637842
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 42.189306661541565
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2.009475380910794
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.6236980695586742
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.02742863320434721
          powers: {aileron: 1}
        - coefficient: 0.13387393175674991
          powers: {beta: 2, aileron: 1}
        - coefficient: -183.8472929827635
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -366.87361600253746
          powers: {beta: 5, aileron: 1}
        - coefficient: 894.7355582334536
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -713.192126811635
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 184.8043365645487
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -346.09100008610994
          powers: {beta: 3, aileron: 1}
        - coefficient: 529.1811767985711
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -203.12769443760337
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 75.61029557786183
          powers: {beta: 1, aileron: 1}
        - coefficient: -111.47536482231087
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 396.44797416583486
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.9129142883046104
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.14510829866313374
          powers: {aileron: 1}
        - coefficient: -7.780090539494846
          powers: {beta: 6, aileron: 1}
        - coefficient: 3.894607668277154
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 40.696199471411354
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -612.2773456870574
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 237.95031944252216
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.13930545001341765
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
    - kind: polynomial
      name: Cl_rudder-30
      terms:
      - coefficient: 8.833839668002383
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: -0.1396019244227497
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 0.016168726294832174
        powers: {rudder: 1}
      - coefficient: -28.501715227189298
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 15.703787005029733
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: 18.743670728092116
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: -16.314857143058564
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: 0.5755100014782562
        powers: {alpha: 6, rudder: 1}
      - coefficient: -1.817532915967673
        powers: {alpha: 5, rudder: 1}
      - coefficient: -23.142004376561466
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -1.977820991269347
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 14.303325861101767
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 11.512717178976898
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: 0.038162782305355004
        powers: {beta: 5, rudder: 1}
      - coefficient: 0.09464994570475424
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 9.272928731130735
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: -6.837669928260624
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 1.9643308790203509
        powers: {alpha: 4, rudder: 1}
      - coefficient: -0.016312146729527695
        powers: {beta: 1, rudder: 1}
      - coefficient: -1.8685657154688287
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: 0.4365119171235141
        powers: {alpha: 2, beta: 4, rudder: 1}
      - coefficient: -21.864878326771215
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -11.144544549899784
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: -0.010600534363232024
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.8343945986598095
        powers: {alpha: 3, rudder: 1}
      - coefficient: 30.370856780172602
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -1.943927145559446
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 4.403613877194496
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: 0.05992496750342387
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 0.09637466972117231
        powers: {alpha: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.023799944345377216]
      scale: 1.0
    - kind: polynomial
      name: Cl_rudder-10
      terms:
      - coefficient: 0.09298946884051147
        powers: {beta: 4, rudder: 1}
      - coefficient: 24.417403663960233
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -24.121175050490308
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: -1.1289246650741698
        powers: {alpha: 6, rudder: 1}
      - coefficient: -15.393918812983674
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 6.913665804528892
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: 14.01716393363169
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -5.266215800932893
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -13.455350938456274
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 3.0572690893611583
        powers: {alpha: 5, rudder: 1}
      - coefficient: -76.15913470875182
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 41.20913917187718
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.012752878235674616
        powers: {rudder: 1}
      - coefficient: -28.583821183629183
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 9.322694926041157
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: 29.11386153503801
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: -0.5754477657610132
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 0.10836747789243266
        powers: {beta: 5, rudder: 1}
      - coefficient: -0.11307192048707473
        powers: {beta: 2, rudder: 1}
      - coefficient: -32.85636635110716
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -35.88157975819389
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: 4.81911777774026
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: 34.00185391307282
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: 17.94646275030152
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: -15.893378644111715
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -21.437505029252677
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: -2.4963854758614548
        powers: {alpha: 4, rudder: 1}
      - coefficient: 0.5622782834585911
        powers: {alpha: 3, rudder: 1}
      - coefficient: 81.94577532893628
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 5.7599020819335065
        powers: {alpha: 2, beta: 2, rudder: 1}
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
      name: Cl_rudder+10
      terms:
      - coefficient: 0.09298946884050592
        powers: {beta: 4, rudder: 1}
      - coefficient: 24.41740366395872
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 24.121175050486816
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: -1.1289246650741482
        powers: {alpha: 6, rudder: 1}
      - coefficient: -15.393918812981287
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 6.913665804525818
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: -14.017163933631295
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: 5.266215800932248
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 13.45535093845677
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 3.057269089361082
        powers: {alpha: 5, rudder: 1}
      - coefficient: -76.15913470874638
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 41.20913917186916
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.012752878235674812
        powers: {rudder: 1}
      - coefficient: 28.58382118362796
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -9.322694926039318
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -29.113861535039256
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 0.5754477657608535
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: -0.10836747789245604
        powers: {beta: 5, rudder: 1}
      - coefficient: -0.1130719204870744
        powers: {beta: 2, rudder: 1}
      - coefficient: -32.85636635109841
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -35.88157975819065
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -4.819117777739221
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: -34.001853913069546
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: -17.94646275029891
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 15.893378644112499
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: 21.43750502924903
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: -2.496385475861369
        powers: {alpha: 4, rudder: 1}
      - coefficient: 0.5622782834585592
        powers: {alpha: 3, rudder: 1}
      - coefficient: 81.94577532892953
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 5.759902081933069
        powers: {alpha: 2, beta: 2, rudder: 1}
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
      name: Cl_rudder+30
      terms:
      - coefficient: 8.83383966800251
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 0.1396019244227439
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 0.016168726294832278
        powers: {rudder: 1}
      - coefficient: -28.50171522718981
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: -15.703787005029353
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: -18.74367072809184
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: 16.31485714305827
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: 0.5755100014782532
        powers: {alpha: 6, rudder: 1}
      - coefficient: -1.8175329159676616
        powers: {alpha: 5, rudder: 1}
      - coefficient: 23.142004376561058
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -1.9778209912693558
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 14.303325861101873
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 11.51271717897702
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -0.038162782305342584
        powers: {beta: 5, rudder: 1}
      - coefficient: -0.09464994570475073
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -9.272928731130609
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 6.837669928260541
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 1.9643308790203347
        powers: {alpha: 4, rudder: 1}
      - coefficient: 0.01631214672952614
        powers: {beta: 1, rudder: 1}
      - coefficient: 1.8685657154687227
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: 0.4365119171235419
        powers: {alpha: 2, beta: 4, rudder: 1}
      - coefficient: -21.864878326771414
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -11.144544549900129
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: -0.010600534363233495
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.8343945986597988
        powers: {alpha: 3, rudder: 1}
      - coefficient: 30.3708567801733
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -1.9439271455594644
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -4.403613877194393
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: -0.05992496750341973
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 0.09637466972116956
        powers: {alpha: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.023799944345377216, 0.49979883125292157]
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
      name: Cm_aileron-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -4.366741899545146
          powers: {beta: 2, aileron: 1}
        - coefficient: -111.05334652782952
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -344.5604811961962
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.1405563434475823
          powers: {aileron: 1}
        - coefficient: 0.8269798793376009
          powers: {beta: 4, aileron: 1}
        - coefficient: 22.183026883106532
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 6.733086876413824
          powers: {beta: 2, aileron: 1}
        - coefficient: -39.68935189631369
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.0890695264819542
          powers: {aileron: 1}
        - coefficient: -66.1752615940208
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -6.4552042541059675
          powers: {beta: 4, aileron: 1}
      - - coefficient: 2.870721771300294
          powers: {beta: 4, aileron: 1}
        - coefficient: 20.57878258262109
          powers: {beta: 6, aileron: 1}
        - coefficient: -400.01972120901974
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 2079.251478715301
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -3043.2820674044788
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -0.016225425890204672
          powers: {aileron: 1}
      - - coefficient: -0.7816628646929689
          powers: {aileron: 1}
        - coefficient: 16.050495101722777
          powers: {beta: 2, aileron: 1}
        - coefficient: -142.81818330107552
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 361.38452794490235
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 8.827549845008463
          powers: {alpha: 1, aileron: 1}
        - coefficient: -191.89781906032798
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -2.01313335040803
          powers: {beta: 2, aileron: 1}
        - coefficient: -33.08595246663911
          powers: {aileron: 1}
        - coefficient: 138.27996678369703
          powers: {alpha: 1, aileron: 1}
        - coefficient: -146.5790330394517
          powers: {alpha: 2, aileron: 1}
        - coefficient: -7.587890939572971
          powers: {beta: 4, aileron: 1}
        - coefficient: 15.77270886117596
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -1.1275711620967097
          powers: {beta: 2, aileron: 1}
        - coefficient: -19.890984518856445
          powers: {aileron: 1}
        - coefficient: 27.970933135647627
          powers: {alpha: 1, aileron: 1}
        - coefficient: 14.764713493543885
          powers: {beta: 6, aileron: 1}
        - coefficient: -28.326361448171046
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 120.20863362726938
          powers: {alpha: 2, aileron: 1}
        - coefficient: -195.92411903220176
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -26.335145564431024
          powers: {beta: 6, aileron: 1}
        - coefficient: 46.07428774840882
          powers: {aileron: 1}
        - coefficient: -18.23180417847633
          powers: {alpha: 1, aileron: 1}
        - coefficient: -164.59434028428012
          powers: {alpha: 2, aileron: 1}
        - coefficient: 256.08173444925734
          powers: {beta: 2, aileron: 1}
        - coefficient: -1019.1149999930129
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1268.151706609895
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 34.31408185278787
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 146.3740495380092
          powers: {alpha: 3, aileron: 1}
        - coefficient: 169.43540728534907
          powers: {beta: 4, aileron: 1}
        - coefficient: -669.6947433699835
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1075.394826085235
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -659.3021207670779
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -480.6331753760621
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 1.7476244390825
          powers: {aileron: 1}
        - coefficient: -500.89058216226914
          powers: {beta: 2, aileron: 1}
        - coefficient: 1027.29681141549
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -479.12814927005286
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -50.750710069313136
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.03994540606303516
          powers: {beta: 5, aileron: 1}
        - coefficient: 1147.4039407451148
          powers: {beta: 4, aileron: 1}
        - coefficient: -2440.7019771910177
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1298.7746971853207
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -44.10529970818154
          powers: {alpha: 1, aileron: 1}
        - coefficient: 81.6887709741743
          powers: {alpha: 2, aileron: 1}
        - coefficient: -39.50689138655377
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -1637.187953585496
          powers: {beta: 4, aileron: 1}
        - coefficient: 2648.860620497383
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -102.56794723561492
          powers: {beta: 3, aileron: 1}
        - coefficient: 177.7991286149203
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1074.121555770603
          powers: {beta: 2, aileron: 1}
        - coefficient: -1791.49849717691
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 739.7585286228247
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 1.0149171908618166
          powers: {aileron: 1}
        - coefficient: 0.8902724708089307
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.4570416892909843
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1324.4911796825907
          powers: {beta: 6, aileron: 1}
        - coefficient: -3606.7932636468518
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 3248.63188089884
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -969.5603478929221
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -1049.8361774560387
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 43.747277541538764
          powers: {beta: 1, aileron: 1}
        - coefficient: -76.89584282574663
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 33.899237567884875
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -77.40844799645943
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -17.68150747978637
          powers: {beta: 1, aileron: 1}
        - coefficient: 13.754443978227021
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 46.68627484427871
          powers: {beta: 4, aileron: 1}
        - coefficient: 82.66768532378099
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -72.64993030436418
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 936.9213167738467
          powers: {beta: 2, aileron: 1}
        - coefficient: -2227.7094528440884
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 79.51014474023464
          powers: {beta: 3, aileron: 1}
        - coefficient: -30.071244233480062
          powers: {aileron: 1}
        - coefficient: 44.6183203125677
          powers: {alpha: 1, aileron: 1}
        - coefficient: -16.628169970192975
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1677.2919696602232
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -401.79907973323265
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -95.01644527389455
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 26.129772830771916
          powers: {alpha: 2, beta: 3, aileron: 1}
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
      name: Cm_aileron-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -81.50064353591057
          powers: {beta: 6, aileron: 1}
        - coefficient: -714.5763649133135
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 0.3721384887337138
          powers: {aileron: 1}
        - coefficient: 30.705422935517262
          powers: {beta: 4, aileron: 1}
        - coefficient: 446.97301105356075
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -51.480964264595826
          powers: {beta: 4, aileron: 1}
        - coefficient: 106.96920686980586
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1.5820325652565297
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.08422396017913092
          powers: {aileron: 1}
        - coefficient: 35.67523100153469
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1055.350347401912
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 65.27291679108852
          powers: {beta: 6, aileron: 1}
        - coefficient: -691.7044567155111
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 2849.84069264415
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -6699.423697525457
          powers: {alpha: 3, beta: 6, aileron: 1}
      - - coefficient: 1.3490172989803078
          powers: {aileron: 1}
        - coefficient: 99.29117966957003
          powers: {beta: 4, aileron: 1}
        - coefficient: -588.125333313914
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 410.378339532012
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 17.081947883303176
          powers: {beta: 2, aileron: 1}
        - coefficient: -7.406954695563137
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.5792112652207495
          powers: {aileron: 1}
        - coefficient: -11.03044162528042
          powers: {beta: 6, aileron: 1}
        - coefficient: 171.0548654885442
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -392.3337610739763
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 9.250287092492277
          powers: {beta: 4, aileron: 1}
        - coefficient: -1.1854643904802655
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.5886270426530257
          powers: {aileron: 1}
      - - coefficient: -92.02807037567645
          powers: {aileron: 1}
        - coefficient: 558.6153054376697
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1161.352817834486
          powers: {alpha: 2, aileron: 1}
        - coefficient: 830.2892436831843
          powers: {alpha: 3, aileron: 1}
        - coefficient: 9.668225720427076
          powers: {beta: 2, aileron: 1}
        - coefficient: -17.152618257233847
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -48.154575847296044
          powers: {aileron: 1}
        - coefficient: -65.12397422472614
          powers: {alpha: 1, aileron: 1}
        - coefficient: 377.4860762367305
          powers: {alpha: 2, aileron: 1}
        - coefficient: -277.8016218603298
          powers: {alpha: 3, aileron: 1}
        - coefficient: -240.74852369305054
          powers: {beta: 2, aileron: 1}
        - coefficient: -536.2468659539242
          powers: {beta: 4, aileron: 1}
        - coefficient: 714.3361659413004
          powers: {beta: 6, aileron: 1}
        - coefficient: -2038.8843073348262
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 1467.2446838731546
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 1078.6890044486606
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1700.594335767248
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1471.8814559911418
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 605.0407999859989
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -1786.5213034617545
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 636.2382998383387
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -13.106363436037343
          powers: {aileron: 1}
        - coefficient: -2296.5983555812413
          powers: {beta: 6, aileron: 1}
        - coefficient: 4887.522377481795
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -2701.8711281627243
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 102.798212374438
          powers: {alpha: 1, aileron: 1}
        - coefficient: -161.19930743058325
          powers: {alpha: 2, aileron: 1}
        - coefficient: 72.61144429526927
          powers: {alpha: 3, aileron: 1}
        - coefficient: 99.733254195829
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 449.6117742059055
          powers: {beta: 2, aileron: 1}
        - coefficient: -971.221462370618
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 520.4804671768445
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 1280.659441493376
          powers: {beta: 4, aileron: 1}
        - coefficient: -3816.3346419499876
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 3832.0248560419936
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -1287.5566039900548
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 540.3714593476643
          powers: {beta: 4, aileron: 1}
        - coefficient: -817.8321649372971
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -2.6966854093034685
          powers: {aileron: 1}
        - coefficient: -993.2744677462199
          powers: {beta: 2, aileron: 1}
        - coefficient: 1647.4941125694004
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -676.8561967985
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 287.69224579265546
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -124.75003395132782
          powers: {beta: 6, aileron: 1}
        - coefficient: 2290.0502006935067
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -3509.2813888309306
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 1407.4805526107323
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -17.096665744386414
          powers: {beta: 1, aileron: 1}
        - coefficient: 31.2398698610851
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -14.654185215505287
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 53.450318456458426
          powers: {beta: 3, aileron: 1}
        - coefficient: -90.70336498747584
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 39.47240752639219
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2.9320606162159155
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -865.1783055877777
          powers: {beta: 6, aileron: 1}
        - coefficient: -13.918782705369143
          powers: {aileron: 1}
        - coefficient: 41.617927315526835
          powers: {alpha: 1, aileron: 1}
        - coefficient: -37.81039837527501
          powers: {alpha: 2, aileron: 1}
        - coefficient: 11.22571254059722
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1042.662293320829
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -307.1280366025133
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -14.672840413201431
          powers: {beta: 4, aileron: 1}
        - coefficient: -455.64157297982507
          powers: {beta: 2, aileron: 1}
        - coefficient: 1314.580637931364
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.0335417850323454
          powers: {beta: 1, aileron: 1}
        - coefficient: 78.36843815400088
          powers: {beta: 3, aileron: 1}
        - coefficient: -49.94509568843999
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1121.7515076367013
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 295.1629939653015
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -158.46922330928928
          powers: {beta: 5, aileron: 1}
        - coefficient: 137.1922294467253
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -20.567777885895755
          powers: {alpha: 2, beta: 5, aileron: 1}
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
      name: Cm_aileron+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 81.50064312286753
          powers: {beta: 6, aileron: 1}
        - coefficient: 714.5763625518298
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.3721384889137782
          powers: {aileron: 1}
        - coefficient: -30.705422803130887
          powers: {beta: 4, aileron: 1}
        - coefficient: -446.9730102051147
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 51.48096431040997
          powers: {beta: 4, aileron: 1}
        - coefficient: -106.96920376159655
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1.582032565084847
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.08422395938970828
          powers: {aileron: 1}
        - coefficient: -35.67523098706047
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1055.3503474816862
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -65.27291644008592
          powers: {beta: 6, aileron: 1}
        - coefficient: 691.704451609308
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -2849.840664020094
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 6699.423658464851
          powers: {alpha: 3, beta: 6, aileron: 1}
      - - coefficient: -1.3490173030489083
          powers: {aileron: 1}
        - coefficient: -99.2911809617683
          powers: {beta: 4, aileron: 1}
        - coefficient: 588.1253413458066
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -410.3783532428387
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -17.081947885907674
          powers: {beta: 2, aileron: 1}
        - coefficient: 7.406954731134235
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.5792112724261774
          powers: {aileron: 1}
        - coefficient: 11.030441171871429
          powers: {beta: 6, aileron: 1}
        - coefficient: -171.0548630154774
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 392.33375775168673
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -9.25028706834648
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.1854643911211462
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.5886270204317527
          powers: {aileron: 1}
      - - coefficient: 92.02806608177582
          powers: {aileron: 1}
        - coefficient: -558.6152808601895
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1161.3527696146575
          powers: {alpha: 2, aileron: 1}
        - coefficient: -830.2892110834503
          powers: {alpha: 3, aileron: 1}
        - coefficient: -9.668225696199968
          powers: {beta: 2, aileron: 1}
        - coefficient: 17.15261820377377
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 48.154565270048835
          powers: {aileron: 1}
        - coefficient: 65.12401014093352
          powers: {alpha: 1, aileron: 1}
        - coefficient: -377.48611726106174
          powers: {alpha: 2, aileron: 1}
        - coefficient: 277.80163761436387
          powers: {alpha: 3, aileron: 1}
        - coefficient: 240.74852345063272
          powers: {beta: 2, aileron: 1}
        - coefficient: 536.2468734210129
          powers: {beta: 4, aileron: 1}
        - coefficient: -714.3361685824829
          powers: {beta: 6, aileron: 1}
        - coefficient: 2038.884315316287
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -1467.2446899096449
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -1078.6890038424438
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1700.5943644785923
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1471.8814561398322
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -605.0408007324037
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1786.521339053108
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -636.2383138301418
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 13.10636332033492
          powers: {aileron: 1}
        - coefficient: 2296.5983676941423
          powers: {beta: 6, aileron: 1}
        - coefficient: -4887.522403911109
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 2701.8711437898583
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -102.79821204079748
          powers: {alpha: 1, aileron: 1}
        - coefficient: 161.19930710046162
          powers: {alpha: 2, aileron: 1}
        - coefficient: -72.61144418398592
          powers: {alpha: 3, aileron: 1}
        - coefficient: -99.73325546107178
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -449.61176965961505
          powers: {beta: 2, aileron: 1}
        - coefficient: 971.2214528109323
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -520.4804621394707
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -1280.6594487699037
          powers: {beta: 4, aileron: 1}
        - coefficient: 3816.3346510569136
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -3832.0248508509917
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 1287.5565968932508
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -540.3714455149072
          powers: {beta: 4, aileron: 1}
        - coefficient: 817.8321425930734
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 2.696685410674384
          powers: {aileron: 1}
        - coefficient: 993.2744632553276
          powers: {beta: 2, aileron: 1}
        - coefficient: -1647.494105246113
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 676.856193813857
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -287.69223677964186
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 124.75006355014415
          powers: {beta: 6, aileron: 1}
        - coefficient: -2290.0502854935203
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 3509.2814680325614
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -1407.480576848797
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -17.096665185802763
          powers: {beta: 1, aileron: 1}
        - coefficient: 31.239868968894164
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -14.654184863370014
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 53.450322389846576
          powers: {beta: 3, aileron: 1}
        - coefficient: -90.70337213489708
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 39.47241076319709
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2.932060617431019
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 865.1783150416207
          powers: {beta: 6, aileron: 1}
        - coefficient: 13.918783071543238
          powers: {aileron: 1}
        - coefficient: -41.61792802223111
          powers: {alpha: 1, aileron: 1}
        - coefficient: 37.8103988267362
          powers: {alpha: 2, aileron: 1}
        - coefficient: -11.225712635951899
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1042.662306397705
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 307.128041133906
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 14.672840396818481
          powers: {beta: 4, aileron: 1}
        - coefficient: 455.6416113675756
          powers: {beta: 2, aileron: 1}
        - coefficient: -1314.5807180347774
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.0335417842272965
          powers: {beta: 1, aileron: 1}
        - coefficient: 78.36843713130969
          powers: {beta: 3, aileron: 1}
        - coefficient: -49.94509499144879
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1121.7515633883925
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -295.1630069058939
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -158.4693155712358
          powers: {beta: 5, aileron: 1}
        - coefficient: 137.19235982276203
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -20.56782389695801
          powers: {alpha: 2, beta: 5, aileron: 1}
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
      name: Cm_aileron+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 4.3667416544600846
          powers: {beta: 2, aileron: 1}
        - coefficient: 111.05334410759436
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 344.5604737735354
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.14055634342264514
          powers: {aileron: 1}
        - coefficient: -0.8269798760597032
          powers: {beta: 4, aileron: 1}
        - coefficient: -22.183026847702475
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -6.733086668809186
          powers: {beta: 2, aileron: 1}
        - coefficient: 39.68934978606906
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.08906952657521182
          powers: {aileron: 1}
        - coefficient: 66.17527024452694
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 6.455204252314956
          powers: {beta: 4, aileron: 1}
      - - coefficient: -2.870721769182923
          powers: {beta: 4, aileron: 1}
        - coefficient: -20.57878259327861
          powers: {beta: 6, aileron: 1}
        - coefficient: 400.0197214397988
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -2079.2514803185713
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 3043.282070787533
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 0.016225425221283573
          powers: {aileron: 1}
      - - coefficient: 0.7816628713619923
          powers: {aileron: 1}
        - coefficient: -16.050495857692333
          powers: {beta: 2, aileron: 1}
        - coefficient: 142.81818973157374
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -361.38454686954935
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -8.827549876426453
          powers: {alpha: 1, aileron: 1}
        - coefficient: 191.89783859453064
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 2.0131333307848513
          powers: {beta: 2, aileron: 1}
        - coefficient: 33.08595244409831
          powers: {aileron: 1}
        - coefficient: -138.27996645574785
          powers: {alpha: 1, aileron: 1}
        - coefficient: 146.57903204212172
          powers: {alpha: 2, aileron: 1}
        - coefficient: 7.587890920391677
          powers: {beta: 4, aileron: 1}
        - coefficient: -15.77270881819324
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 1.1275711629999885
          powers: {beta: 2, aileron: 1}
        - coefficient: 19.890989014511536
          powers: {aileron: 1}
        - coefficient: -27.970954640166887
          powers: {alpha: 1, aileron: 1}
        - coefficient: -14.764713561037388
          powers: {beta: 6, aileron: 1}
        - coefficient: 28.32636160500805
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -120.2085982156773
          powers: {alpha: 2, aileron: 1}
        - coefficient: 195.92409893533457
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 26.335145413487094
          powers: {beta: 6, aileron: 1}
        - coefficient: -46.07428723029554
          powers: {aileron: 1}
        - coefficient: 18.23180329864987
          powers: {alpha: 1, aileron: 1}
        - coefficient: 164.5943402262911
          powers: {alpha: 2, aileron: 1}
        - coefficient: -256.08173633845615
          powers: {beta: 2, aileron: 1}
        - coefficient: 1019.1150106038642
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1268.151725765672
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -34.31408166411847
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -146.3740490812729
          powers: {alpha: 3, aileron: 1}
        - coefficient: -169.4354099490336
          powers: {beta: 4, aileron: 1}
        - coefficient: 669.6947503148318
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1075.3948291407437
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 659.3021186916128
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 480.6331866376751
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -1.7476245480484478
          powers: {aileron: 1}
        - coefficient: 500.8905650240889
          powers: {beta: 2, aileron: 1}
        - coefficient: -1027.2967658936557
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 479.1281100472663
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 50.75072087009761
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.0399454090945375
          powers: {beta: 5, aileron: 1}
        - coefficient: -1147.4039284537403
          powers: {beta: 4, aileron: 1}
        - coefficient: 2440.7019513830414
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1298.7746835927014
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 44.10530003656944
          powers: {alpha: 1, aileron: 1}
        - coefficient: -81.6887713266539
          powers: {alpha: 2, aileron: 1}
        - coefficient: 39.506891519853994
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 1637.187934254725
          powers: {beta: 4, aileron: 1}
        - coefficient: -2648.860588674022
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -102.5679439041694
          powers: {beta: 3, aileron: 1}
        - coefficient: 177.79912297058368
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1074.121548196975
          powers: {beta: 2, aileron: 1}
        - coefficient: 1791.4984846704644
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -739.7585234636206
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -1.0149173552220812
          powers: {aileron: 1}
        - coefficient: -0.8902721989703541
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.4570415769414824
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1324.491197273778
          powers: {beta: 6, aileron: 1}
        - coefficient: 3606.7933148734032
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -3248.6319295298936
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 969.5603630066689
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 1049.8361643767391
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 43.74727626977864
          powers: {beta: 1, aileron: 1}
        - coefficient: -76.89584066563863
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 33.89923665336024
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -77.4084456128384
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -17.681507319997067
          powers: {beta: 1, aileron: 1}
        - coefficient: 13.75444386847355
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -46.68626351082912
          powers: {beta: 4, aileron: 1}
        - coefficient: -82.66770086319062
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 72.64993563057013
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -936.921335060078
          powers: {beta: 2, aileron: 1}
        - coefficient: 2227.709485855649
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 79.51014532622904
          powers: {beta: 3, aileron: 1}
        - coefficient: 30.071244450913962
          powers: {aileron: 1}
        - coefficient: -44.61832061136403
          powers: {alpha: 1, aileron: 1}
        - coefficient: 16.62817007284232
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1677.2919891464635
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 401.7990834689481
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -95.01644639300794
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 26.129773322889708
          powers: {alpha: 2, beta: 3, aileron: 1}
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
      name: Cm_rudder-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.15091336957220164
          powers: {rudder: 1}
        - coefficient: -0.26991404793683615
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.15155400497927865
          powers: {rudder: 1}
        - coefficient: -0.4088269164997012
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.12287732166147901
          powers: {rudder: 1}
        - coefficient: -0.5637506452092848
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.0858046531997748
          powers: {rudder: 1}
        - coefficient: 1.5572449764222571
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.40223031352223376
          powers: {beta: 1, rudder: 1}
        - coefficient: 1.6528162593925335
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.2920192762501004
          powers: {beta: 3, rudder: 1}
        - coefficient: -5.147355090087738
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.11402886710315077
          powers: {rudder: 1}
        - coefficient: 3.531100229028097
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.8414683868890027
          powers: {beta: 1, rudder: 1}
        - coefficient: -3.524867201796549
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.3473568251904946
          powers: {rudder: 1}
        - coefficient: -0.7484737313997855
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.291396733100144
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.768810789893443
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.9699335716029115
          powers: {rudder: 1}
        - coefficient: -2.7295965044766572
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.7441651654075332
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.29424941537343297
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.04765469490999749
          powers: {rudder: 1}
        - coefficient: -1.506377731848821
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.3533326772205325
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1.5345902000393985
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.4675205650328704
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.3141987088288861
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.37992537574500373
          powers: {alpha: 2, rudder: 1}
        - coefficient: 23.52326244950085
          powers: {beta: 4, rudder: 1}
        - coefficient: -46.37925096517674
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 22.984097664539618
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -70.10680881368793
          powers: {beta: 3, rudder: 1}
        - coefficient: 152.72102072846604
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -84.3573385705822
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 116.05868811908479
          powers: {beta: 5, rudder: 1}
        - coefficient: -260.0709689778676
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 146.21958573772494
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: 5.4227767598397385
          powers: {rudder: 1}
        - coefficient: -10.478453553606263
          powers: {alpha: 1, rudder: 1}
        - coefficient: 5.930538665516142
          powers: {alpha: 2, rudder: 1}
        - coefficient: 55.087510988111454
          powers: {beta: 1, rudder: 1}
        - coefficient: -129.03460991952315
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 99.53116801468593
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -25.401822265438973
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -12.552116592372156
          powers: {beta: 2, rudder: 1}
        - coefficient: 11.035879904029814
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 20.852831889868483
          powers: {beta: 4, rudder: 1}
        - coefficient: -17.622029351973225
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.8807168944826667
          powers: {alpha: 3, rudder: 1}
        - coefficient: -4.423693507422776
          powers: {beta: 5, rudder: 1}
        - coefficient: 2.779448439301999
          powers: {beta: 3, rudder: 1}
      - - coefficient: -39.050496931392416
          powers: {rudder: 1}
        - coefficient: 89.8558336170275
          powers: {alpha: 1, rudder: 1}
        - coefficient: -17.519218773890387
          powers: {beta: 2, rudder: 1}
        - coefficient: -57.002916165207225
          powers: {beta: 1, rudder: 1}
        - coefficient: 128.74183652977212
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -67.91639940895848
          powers: {alpha: 2, rudder: 1}
        - coefficient: 16.615945740054165
          powers: {alpha: 3, rudder: 1}
        - coefficient: 29.45485389337328
          powers: {beta: 4, rudder: 1}
        - coefficient: -99.20489622329072
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 24.83953057526581
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 14.726453078630785
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -24.26804824689915
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -24.571557161649377
          powers: {beta: 5, rudder: 1}
        - coefficient: 17.1160644664471
          powers: {beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.023799944345377216]
      scale: 1.0
    - kind: blended
      name: Cm_rudder-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.20538034920103945
          powers: {rudder: 1}
        - coefficient: -4.848977607558824
          powers: {beta: 6, rudder: 1}
      - - coefficient: 0.1384125857419719
          powers: {rudder: 1}
        - coefficient: -1.1252977299488802
          powers: {beta: 6, rudder: 1}
      - - coefficient: 0.17049308751053482
          powers: {rudder: 1}
        - coefficient: -3.6457196212157634
          powers: {beta: 6, rudder: 1}
      - - coefficient: 0.13367575809949672
          powers: {rudder: 1}
      - - coefficient: 0.04955698818357691
          powers: {rudder: 1}
      - - coefficient: -0.09770846807986117
          powers: {rudder: 1}
        - coefficient: -0.4632126755387124
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.5208082714683436
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.43178936989153127
          powers: {rudder: 1}
        - coefficient: -1.2219615997505415
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.3546989943992859
          powers: {rudder: 1}
        - coefficient: -1.628968148418454
          powers: {beta: 5, rudder: 1}
        - coefficient: 149.8387904400174
          powers: {beta: 6, rudder: 1}
        - coefficient: -344.81454653079726
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 198.40811611681113
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -0.5959440637477894
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.2874721803636355
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.845715525180068
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.4165866897190761
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 603.5077716932258
          powers: {beta: 1, rudder: 1}
        - coefficient: -1569.9178875708449
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 1363.6038666253078
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -395.62825818738753
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 18.266750751860926
          powers: {beta: 4, rudder: 1}
        - coefficient: -102.8859009461572
          powers: {beta: 6, rudder: 1}
        - coefficient: 84.03414556902506
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -153.38208384711646
          powers: {beta: 2, rudder: 1}
        - coefficient: 316.23576781352796
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -216.62303632023148
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 46.33196021702362
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -20.20428906000109
          powers: {beta: 5, rudder: 1}
        - coefficient: 93.14691893920379
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -132.94103166830394
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 59.059762819292324
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -69.6651698069115
          powers: {rudder: 1}
        - coefficient: 181.8083215408136
          powers: {alpha: 1, rudder: 1}
        - coefficient: -156.55040067614087
          powers: {alpha: 2, rudder: 1}
        - coefficient: 44.742096438965454
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -89.58497419998524
          powers: {beta: 1, rudder: 1}
        - coefficient: 190.3094066236416
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 32.27671271117299
          powers: {beta: 4, rudder: 1}
        - coefficient: -93.52032276767608
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -189.73247315421338
          powers: {beta: 5, rudder: 1}
        - coefficient: 144.68749912598577
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 339.1625972276438
          powers: {rudder: 1}
        - coefficient: -788.1860680156351
          powers: {alpha: 1, rudder: 1}
        - coefficient: -12.321160376398353
          powers: {beta: 2, rudder: 1}
        - coefficient: 614.7869485151554
          powers: {alpha: 2, rudder: 1}
        - coefficient: -160.42394551771918
          powers: {alpha: 3, rudder: 1}
        - coefficient: -1585.561678978231
          powers: {beta: 6, rudder: 1}
        - coefficient: 2800.460809180868
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -1591.8329469547325
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 284.61629341215695
          powers: {alpha: 3, beta: 6, rudder: 1}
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
      name: Cm_rudder+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.20538034911749978
          powers: {rudder: 1}
        - coefficient: 4.848977607637354
          powers: {beta: 6, rudder: 1}
      - - coefficient: -0.13841258594122685
          powers: {rudder: 1}
        - coefficient: 1.1252977297874573
          powers: {beta: 6, rudder: 1}
      - - coefficient: -0.1704930870058241
          powers: {rudder: 1}
        - coefficient: 3.6457196214573733
          powers: {beta: 6, rudder: 1}
      - - coefficient: -0.1336757589656592
          powers: {rudder: 1}
      - - coefficient: -0.04955698679057238
          powers: {rudder: 1}
      - - coefficient: 0.09770845647189799
          powers: {rudder: 1}
        - coefficient: 0.46321267226086077
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.5208082505265622
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.43178937204895423
          powers: {rudder: 1}
        - coefficient: 1.221961610733328
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.3546989893681751
          powers: {rudder: 1}
        - coefficient: -1.628968136555208
          powers: {beta: 5, rudder: 1}
        - coefficient: -149.8388205302675
          powers: {beta: 6, rudder: 1}
        - coefficient: 344.8146094849694
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -198.40814897241054
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 0.5959442557686327
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.2874698820619164
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.8457131019539492
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.4165864027820552
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 603.507793562732
          powers: {beta: 1, rudder: 1}
        - coefficient: -1569.9179441522467
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 1363.603915320429
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -395.62827212866347
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -18.266750708895966
          powers: {beta: 4, rudder: 1}
        - coefficient: 102.88590457030742
          powers: {beta: 6, rudder: 1}
        - coefficient: -84.03414858296955
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 153.38232343426174
          powers: {beta: 2, rudder: 1}
        - coefficient: -316.2363646006372
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 216.62353089014914
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -46.33209658026814
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -20.20442627315438
          powers: {beta: 5, rudder: 1}
        - coefficient: 93.14727053069613
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -132.94133133650652
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 59.05984778022409
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 69.66514670660455
          powers: {rudder: 1}
        - coefficient: -181.80826248771453
          powers: {alpha: 1, rudder: 1}
        - coefficient: 156.55035041958826
          powers: {alpha: 2, rudder: 1}
        - coefficient: -44.74208219936184
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -89.58497063939366
          powers: {beta: 1, rudder: 1}
        - coefficient: 190.30940189983505
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -32.276712718289716
          powers: {beta: 4, rudder: 1}
        - coefficient: -93.52032120202733
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -189.73247513263797
          powers: {beta: 5, rudder: 1}
        - coefficient: 144.68750047554337
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -339.1626165476479
          powers: {rudder: 1}
        - coefficient: 788.1861049506258
          powers: {alpha: 1, rudder: 1}
        - coefficient: 12.321160422737034
          powers: {beta: 2, rudder: 1}
        - coefficient: -614.7869719282046
          powers: {alpha: 2, rudder: 1}
        - coefficient: 160.42395043364215
          powers: {alpha: 3, rudder: 1}
        - coefficient: 1585.5607634514952
          powers: {beta: 6, rudder: 1}
        - coefficient: -2800.458803390347
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 1591.831487770261
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -284.61594080757396
          powers: {alpha: 3, beta: 6, rudder: 1}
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
      name: Cm_rudder+30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.1509133695816806
          powers: {rudder: 1}
        - coefficient: -0.2699140479267759
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.15155400495627838
          powers: {rudder: 1}
        - coefficient: -0.4088269165274164
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.12287732172272667
          powers: {rudder: 1}
        - coefficient: -0.5637506450971603
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.08580465308215338
          powers: {rudder: 1}
        - coefficient: 1.557244976395295
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.40223031349084765
          powers: {beta: 1, rudder: 1}
        - coefficient: 1.652816259240158
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.2920192755875329
          powers: {beta: 3, rudder: 1}
        - coefficient: -5.14735508767917
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.11402886736671283
          powers: {rudder: 1}
        - coefficient: 3.531100229071718
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.8414683869144726
          powers: {beta: 1, rudder: 1}
        - coefficient: -3.52486720202389
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.34735683031964376
          powers: {rudder: 1}
        - coefficient: 0.7484737419954206
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.2913967330808941
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.7688107897501226
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.9699336882389266
          powers: {rudder: 1}
        - coefficient: 2.729596831996832
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.744165397573617
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.29424941578129954
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.04765502751584551
          powers: {rudder: 1}
        - coefficient: 1.5063777318902594
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.3533326772779057
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1.534590191656171
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.4675205555463562
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.3141980023745807
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.3799249988205217
          powers: {alpha: 2, rudder: 1}
        - coefficient: -23.52326244769353
          powers: {beta: 4, rudder: 1}
        - coefficient: 46.37925096122398
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -22.98409766236211
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -70.10680851876978
          powers: {beta: 3, rudder: 1}
        - coefficient: 152.72102010099906
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -84.35733823835425
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 116.05868779658485
          powers: {beta: 5, rudder: 1}
        - coefficient: -260.070968289162
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 146.21958537184227
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -5.422780736711208
          powers: {rudder: 1}
        - coefficient: 10.478463430458032
          powers: {alpha: 1, rudder: 1}
        - coefficient: -5.930546850536658
          powers: {alpha: 2, rudder: 1}
        - coefficient: 55.08751030759936
          powers: {beta: 1, rudder: 1}
        - coefficient: -129.0346084602252
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 99.53116701723876
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -25.401822054180684
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 12.552116592385904
          powers: {beta: 2, rudder: 1}
        - coefficient: -11.035879903994802
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -20.85283188993352
          powers: {beta: 4, rudder: 1}
        - coefficient: 17.62202935193245
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.8807191577464417
          powers: {alpha: 3, rudder: 1}
        - coefficient: -4.423693506679234
          powers: {beta: 5, rudder: 1}
        - coefficient: 2.7794484386474
          powers: {beta: 3, rudder: 1}
      - - coefficient: 39.050491699235884
          powers: {rudder: 1}
        - coefficient: -89.85582301029714
          powers: {alpha: 1, rudder: 1}
        - coefficient: 17.519218766652116
          powers: {beta: 2, rudder: 1}
        - coefficient: -57.00288525260152
          powers: {beta: 1, rudder: 1}
        - coefficient: 128.74177150393695
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 67.91639223608564
          powers: {alpha: 2, rudder: 1}
        - coefficient: -16.615944121964
          powers: {alpha: 3, rudder: 1}
        - coefficient: -29.45485387926881
          powers: {beta: 4, rudder: 1}
        - coefficient: -99.20485063394726
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 24.839519922623243
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -14.726453073547521
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 24.268048236994215
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -24.571557161667112
          powers: {beta: 5, rudder: 1}
        - coefficient: 17.116064466485224
          powers: {beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.023799944345377216, 0.49979883125292157]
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
      name: Cn_aileron-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.025574635558239838
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.18452395306878477
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1.0607699598460159
          powers: {beta: 5, aileron: 1}
        - coefficient: -6.987098880296645
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.07154329496188253
          powers: {beta: 5, aileron: 1}
        - coefficient: -55.34928520134237
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 3.9419680641292043
          powers: {beta: 3, aileron: 1}
        - coefficient: 59.493385674223404
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.09118048621593847
          powers: {beta: 1, aileron: 1}
        - coefficient: 194.84613210392425
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2.702556067777656
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 13.910236443943186
          powers: {beta: 5, aileron: 1}
        - coefficient: 19.910312970810043
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -37.35322273914798
          powers: {beta: 3, aileron: 1}
        - coefficient: -769.3729860368185
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 4617.186181144749
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1.2339890383011296
          powers: {beta: 1, aileron: 1}
        - coefficient: -8.356077462571216
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 15.48742282596697
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.2854682353106432
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.258971636897842
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -28.14420325999622
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.4470824843246792
          powers: {aileron: 1}
        - coefficient: 4.0355305216672654
          powers: {alpha: 1, aileron: 1}
        - coefficient: 142.08084526061302
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 130.46462422260657
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -3281.7499974187504
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 19.402583870081006
          powers: {alpha: 2, aileron: 1}
        - coefficient: 92.98650846467993
          powers: {alpha: 3, aileron: 1}
        - coefficient: -93.33765545701797
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 9.071055034930717
          powers: {beta: 2, aileron: 1}
        - coefficient: 43.61162099814856
          powers: {beta: 3, aileron: 1}
        - coefficient: 63.15002283780013
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -21.57306992627929
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -29.491490482764167
          powers: {beta: 5, aileron: 1}
        - coefficient: -59.065410199543486
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -198.20439014918523
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -364.7219483791321
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1684.3092654676993
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -12.561066368133911
          powers: {aileron: 1}
        - coefficient: 46.551693260549165
          powers: {alpha: 1, aileron: 1}
        - coefficient: -46.12701208820238
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -67.36183257333309
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.6441221092323065
          powers: {beta: 2, aileron: 1}
        - coefficient: 5.826371409520746
          powers: {beta: 3, aileron: 1}
        - coefficient: -3.02684045513625
          powers: {beta: 4, aileron: 1}
        - coefficient: 17.85287235449422
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -26.025821529149823
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 10.832093316403904
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 453.36626255222154
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -502.84935267607335
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -17.681610541193997
          powers: {beta: 3, aileron: 1}
        - coefficient: 31.883727803014697
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.7931538583136306
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -79.64239151474354
          powers: {beta: 5, aileron: 1}
        - coefficient: 2.989848460083645
          powers: {beta: 1, aileron: 1}
        - coefficient: -28.985441759475652
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 83.59154848476982
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -76.46687435956233
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.7484993180928109
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.969971952968777
          powers: {beta: 6, aileron: 1}
        - coefficient: 18.448673722630062
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -19.294036594299012
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.07716152476721724
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.019643842569498672
          powers: {aileron: 1}
        - coefficient: 0.024836355916009936
          powers: {alpha: 1, aileron: 1}
        - coefficient: 303.47907025914947
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -293.9674725656368
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1.3483174938553641
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -17.847589746828085
          powers: {beta: 3, aileron: 1}
        - coefficient: 35.0758705490821
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 34.13918931844017
          powers: {beta: 1, aileron: 1}
        - coefficient: -10.954614911308877
          powers: {aileron: 1}
        - coefficient: -32.16056795076694
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 21.978507355716992
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1.4471158298361475
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.0472629821497836
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 43.53404069927667
          powers: {alpha: 1, aileron: 1}
        - coefficient: -5.914220180246322
          powers: {beta: 4, aileron: 1}
        - coefficient: 8.376178406425447
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -85.58557554686278
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 54.24421910192735
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 39.509136474099094
          powers: {beta: 5, aileron: 1}
        - coefficient: -51.716451598876276
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 6.458616502369091
          powers: {beta: 6, aileron: 1}
        - coefficient: -9.135334989685559
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -57.79888404539793
          powers: {alpha: 2, aileron: 1}
        - coefficient: 25.645416166618546
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -51.00184975511121
          powers: {beta: 1, aileron: 1}
        - coefficient: 148.16322961432803
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -143.2553867412469
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 45.95160711964601
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 35.907701328577986
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.023683006502247417
          powers: {beta: 2, aileron: 1}
        - coefficient: -350.4831856544315
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 620.4761990850014
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 63.21694865106524
          powers: {beta: 5, aileron: 1}
        - coefficient: 231.3053744051342
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -707.7371839180042
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.003862940022452851
          powers: {aileron: 1}
        - coefficient: -307.60131501092474
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 416.0833401621083
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 346.19034222811047
          powers: {beta: 1, aileron: 1}
        - coefficient: -841.1628989569047
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 667.9176414793527
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -171.77020940689619
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -915.9033404645642
          powers: {beta: 3, aileron: 1}
        - coefficient: 2674.843560462934
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2520.056605631141
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 769.6465901382583
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 747.7175547788839
          powers: {beta: 5, aileron: 1}
        - coefficient: -2616.5129792182333
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2776.3328998473407
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -925.4873324491585
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 3.247166584766301
          powers: {aileron: 1}
        - coefficient: -5.626095193987799
          powers: {alpha: 1, aileron: 1}
        - coefficient: 2.4380677157014428
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 501.72406623325463
          powers: {beta: 1, aileron: 1}
        - coefficient: -1245.7172095796273
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1024.325275631558
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -278.4894455665276
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.2074210499824662
          powers: {aileron: 1}
        - coefficient: 509.1304511936974
          powers: {beta: 3, aileron: 1}
        - coefficient: -850.7377009928069
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 355.48961054290675
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2771.4465174986694
          powers: {beta: 5, aileron: 1}
        - coefficient: 5897.345868617273
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -4087.2006754127806
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 913.2730962330938
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.8993964792284578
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
    - kind: blended
      name: Cn_aileron-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 1.291237751626199
          powers: {beta: 5, aileron: 1}
        - coefficient: 14.37856073863062
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.3510846837238615
          powers: {beta: 3, aileron: 1}
        - coefficient: -9.077135195033234
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -89.30266490563902
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1.0827853448879008
          powers: {beta: 5, aileron: 1}
        - coefficient: 55.606928763717676
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 6.130508781615741
          powers: {beta: 3, aileron: 1}
        - coefficient: -11.810788150704507
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -33.297625345258616
          powers: {beta: 5, aileron: 1}
        - coefficient: 264.1633589605246
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1176.0458494146592
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1155.4205490609481
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 113.99381496442538
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.07362308360498228
          powers: {beta: 1, aileron: 1}
      - - coefficient: 0.19760272697921716
          powers: {beta: 1, aileron: 1}
        - coefficient: -35.13253251698102
          powers: {beta: 3, aileron: 1}
        - coefficient: 36.68389823627541
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 538.7921845924594
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1392.423350569708
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.0956549062092318
          powers: {beta: 2, aileron: 1}
        - coefficient: 89.7463350753249
          powers: {beta: 5, aileron: 1}
        - coefficient: -366.9906291369118
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 377.807731400812
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.3843860839345395
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.4847173212750228
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.17268950751814
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.13616386490698604
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.007906935805451135
          powers: {aileron: 1}
        - coefficient: 1.8728200926054264
          powers: {beta: 5, aileron: 1}
        - coefficient: 9.699729379738349
          powers: {beta: 3, aileron: 1}
        - coefficient: 70.40141012676966
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -102.42933773366721
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -269.01013265339543
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -1.096667322596953
          powers: {beta: 6, aileron: 1}
        - coefficient: 6.556422905345703
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -9.429581614334957
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: 8.289960400648745
          powers: {beta: 1, aileron: 1}
        - coefficient: 25.4088835952617
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -191.38454525570518
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 222.04887196796702
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.25487331893043363
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.32465824449975506
          powers: {beta: 5, aileron: 1}
        - coefficient: 99.4098098411928
          powers: {beta: 3, aileron: 1}
        - coefficient: -121.09413472861642
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -256.0578717276609
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 323.3974618439745
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.3623283287494823
          powers: {aileron: 1}
        - coefficient: 0.21518476864766004
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.7007193556059957
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1.0471568240540785
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.7509658363024837
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.15816628083433684
          powers: {aileron: 1}
        - coefficient: -0.2104525133873227
          powers: {alpha: 1, aileron: 1}
        - coefficient: -44.758910257121
          powers: {beta: 3, aileron: 1}
        - coefficient: 180.85447944929808
          powers: {beta: 5, aileron: 1}
        - coefficient: -469.3268174394341
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 213.83674265549698
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 130.5774956158306
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -40.06894931095427
          powers: {beta: 1, aileron: 1}
        - coefficient: -20.886468643075954
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 243.59379590013003
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -195.79989812227018
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.9128044801433862
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.1907629106238513
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 186.95167749967823
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -221.14112782627475
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 63.812633266342075
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 85.3883618462622
          powers: {beta: 1, aileron: 1}
        - coefficient: -201.91181813225015
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 151.69376266761807
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -35.29475396741485
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 27.180864758941112
          powers: {beta: 3, aileron: 1}
        - coefficient: 272.06920475114265
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -679.4979876303734
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 386.10202169917716
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -333.71877396209493
          powers: {beta: 5, aileron: 1}
        - coefficient: 178.86414990209573
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 742.8549195511816
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -597.0350365682863
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -497.6124034156292
          powers: {beta: 1, aileron: 1}
        - coefficient: 1150.114030775729
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 393.3315862122729
          powers: {beta: 3, aileron: 1}
        - coefficient: -1358.2475137450049
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1375.1097141256623
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -419.3892564433584
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1056.3883851253315
          powers: {beta: 5, aileron: 1}
        - coefficient: -853.272636158351
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 196.9488027559558
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2.647506250916836
          powers: {aileron: 1}
        - coefficient: 4.662290529578461
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.0520295546310714
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1671.169267317869
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 645.3085995010297
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -492.0796957839049
          powers: {beta: 1, aileron: 1}
        - coefficient: -3670.2375064333974
          powers: {beta: 3, aileron: 1}
        - coefficient: 7367.823914646357
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -17.489697116350154
          powers: {aileron: 1}
        - coefficient: 25.95032130646595
          powers: {alpha: 1, aileron: 1}
        - coefficient: -9.668898622012852
          powers: {alpha: 2, aileron: 1}
        - coefficient: 8637.758157065779
          powers: {beta: 5, aileron: 1}
        - coefficient: 1387.1742524147164
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1244.2339415631814
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4812.8579759221975
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1020.176260349563
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -18482.755425195355
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 13079.965220929054
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -3061.912653838253
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 356.78677505695083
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
      name: Cn_aileron+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -1.2912393529293928
          powers: {beta: 5, aileron: 1}
        - coefficient: -14.3785688335235
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.3510876131577888
          powers: {beta: 3, aileron: 1}
        - coefficient: 9.077159207343456
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 89.30273305388496
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1.0828016710963804
          powers: {beta: 5, aileron: 1}
        - coefficient: -55.60705568383984
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -6.130534518721087
          powers: {beta: 3, aileron: 1}
        - coefficient: 11.810957043244677
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 33.2977579389895
          powers: {beta: 5, aileron: 1}
        - coefficient: -264.16493324619006
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1176.0511359280029
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1155.4334459902284
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -113.99443094483819
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.07362308389863235
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.1976027249398953
          powers: {beta: 1, aileron: 1}
        - coefficient: 35.132585217566174
          powers: {beta: 3, aileron: 1}
        - coefficient: -36.68405592193292
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -538.7921112937413
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1392.4235174453656
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.09565490619375287
          powers: {beta: 2, aileron: 1}
        - coefficient: -89.74600001365656
          powers: {beta: 5, aileron: 1}
        - coefficient: 366.98959009049145
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -377.8068752059856
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.3843860838322883
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.4847172704967344
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.17268969664131675
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.13616386489025942
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.007906935796914566
          powers: {aileron: 1}
        - coefficient: -1.8728202274363455
          powers: {beta: 5, aileron: 1}
        - coefficient: -9.699778057656065
          powers: {beta: 3, aileron: 1}
        - coefficient: -70.40118568811658
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 102.42902440545977
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 269.01022156457157
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -1.0966673221666574
          powers: {beta: 6, aileron: 1}
        - coefficient: 6.556422903316754
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -9.429581611853507
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: -8.289962742943835
          powers: {beta: 1, aileron: 1}
        - coefficient: -25.40887251159963
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 191.38452757089408
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -222.04886247661273
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.25487331893083426
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.32465823239594616
          powers: {beta: 5, aileron: 1}
        - coefficient: -99.40984517462076
          powers: {beta: 3, aileron: 1}
        - coefficient: 121.09438781092105
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 256.05733148633976
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -323.39709258280476
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.3623283281060071
          powers: {aileron: 1}
        - coefficient: 0.2151847684734412
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.7007193558842673
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1.0471568216713232
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.7509658340757954
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.15816628098082205
          powers: {aileron: 1}
        - coefficient: -0.2104525135669825
          powers: {alpha: 1, aileron: 1}
        - coefficient: 44.75887759090272
          powers: {beta: 3, aileron: 1}
        - coefficient: -180.85447772164187
          powers: {beta: 5, aileron: 1}
        - coefficient: 469.3268103956456
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -213.83673284136626
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -130.57750029443616
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 40.068948296786346
          powers: {beta: 1, aileron: 1}
        - coefficient: 20.886473322755474
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -243.5938030718844
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 195.79990177262857
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.9128044801615579
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.190762910645516
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -186.9515895168669
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 221.14105570520118
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -63.81261749887006
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -85.38836295842009
          powers: {beta: 1, aileron: 1}
        - coefficient: 201.9118208945719
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -151.69376486491075
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 35.29475451143053
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -27.180856697052718
          powers: {beta: 3, aileron: 1}
        - coefficient: -272.0692266506851
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 679.4980075300529
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -386.10202774976904
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 333.71877771236024
          powers: {beta: 5, aileron: 1}
        - coefficient: -178.86416016335633
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -742.8549103071139
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 597.0350338396553
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 497.61240462959285
          powers: {beta: 1, aileron: 1}
        - coefficient: -1150.1140336245653
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -393.33158666861783
          powers: {beta: 3, aileron: 1}
        - coefficient: 1358.2475150199652
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1375.1097152955588
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 419.3892567971271
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -1056.3883857247054
          powers: {beta: 5, aileron: 1}
        - coefficient: 853.2726383810124
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -196.94880333219425
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2.6475062360821426
          powers: {aileron: 1}
        - coefficient: 4.6622905036600075
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.05202954333222
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1671.1692683028107
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -645.3085999056943
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 492.0796938563518
          powers: {beta: 1, aileron: 1}
        - coefficient: 3670.2375004455384
          powers: {beta: 3, aileron: 1}
        - coefficient: -7367.8239019323555
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -17.48969721745258
          powers: {aileron: 1}
        - coefficient: 25.95032144750832
          powers: {alpha: 1, aileron: 1}
        - coefficient: -9.668898671188279
          powers: {alpha: 2, aileron: 1}
        - coefficient: -8637.758154521785
          powers: {beta: 5, aileron: 1}
        - coefficient: -1387.1742485065242
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1244.2339389256888
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4812.857966919089
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1020.1762582235924
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 18482.755420240177
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -13079.965217715684
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 3061.9126531445177
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -356.7867744645379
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
      name: Cn_aileron+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: 0.025574635589581233
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.18452395331306848
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1.0607677290043669
          powers: {beta: 5, aileron: 1}
        - coefficient: 6.987087150013527
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.07152182398050963
          powers: {beta: 5, aileron: 1}
        - coefficient: 55.34911607842375
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -3.941967234761181
          powers: {beta: 3, aileron: 1}
        - coefficient: -59.49338019291086
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.09118049032919112
          powers: {beta: 1, aileron: 1}
        - coefficient: -194.84612265256922
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2.702556107333736
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -13.9100475052291
          powers: {beta: 5, aileron: 1}
        - coefficient: -19.912250544040283
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 37.353215291930155
          powers: {beta: 3, aileron: 1}
        - coefficient: 769.3804906068024
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -4617.200958047897
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1.233989070564089
          powers: {beta: 1, aileron: 1}
        - coefficient: 8.35607769411238
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -15.487423270466829
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.2854682348214205
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.2589716238598343
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -28.144203286784137
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.44708248415704094
          powers: {aileron: 1}
        - coefficient: 4.035530518630023
          powers: {alpha: 1, aileron: 1}
        - coefficient: -142.08078893805308
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -130.46488051959332
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 3281.750199712903
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 19.402583874221442
          powers: {alpha: 2, aileron: 1}
        - coefficient: 92.98650835542534
          powers: {alpha: 3, aileron: 1}
        - coefficient: -93.33765499686004
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 9.071055016508334
          powers: {beta: 2, aileron: 1}
        - coefficient: -43.61160124764255
          powers: {beta: 3, aileron: 1}
        - coefficient: -63.150100182699106
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -21.573069886423372
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 29.491536364679824
          powers: {beta: 5, aileron: 1}
        - coefficient: 59.065556222274765
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 198.20436496260606
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 364.72202762514223
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1684.3110713914218
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -12.561066362870978
          powers: {aileron: 1}
        - coefficient: 46.551693246271675
          powers: {alpha: 1, aileron: 1}
        - coefficient: -46.127012080199506
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 67.36188011586917
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.6441221085921088
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.826371352954886
          powers: {beta: 3, aileron: 1}
        - coefficient: -3.0268404541543337
          powers: {beta: 4, aileron: 1}
        - coefficient: 17.85287234929614
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -26.02582152362438
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -10.83185755313795
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -453.3674128550344
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 502.8504321419524
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 17.681609367249195
          powers: {beta: 3, aileron: 1}
        - coefficient: -31.883724914327356
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1.7931525858246022
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 79.64242655445007
          powers: {beta: 5, aileron: 1}
        - coefficient: -2.9898479063985985
          powers: {beta: 1, aileron: 1}
        - coefficient: 28.98543842147788
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -83.59154168321514
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 76.46686964517157
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.7484993165755999
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.9699719382071788
          powers: {beta: 6, aileron: 1}
        - coefficient: 18.448673669617087
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -19.2940365467445
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.0771615246626459
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.019643843555428447
          powers: {aileron: 1}
        - coefficient: 0.0248363538108557
          powers: {alpha: 1, aileron: 1}
        - coefficient: -303.4791872002768
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 293.9675698679463
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1.3483174913367002
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 17.847578829435605
          powers: {beta: 3, aileron: 1}
        - coefficient: -35.07583401846598
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -34.13918852583262
          powers: {beta: 1, aileron: 1}
        - coefficient: -10.95461485629469
          powers: {aileron: 1}
        - coefficient: 32.160528232585136
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -21.978493547650285
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1.44711583029049
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.0472629826929527
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 43.53404048852863
          powers: {alpha: 1, aileron: 1}
        - coefficient: -5.914220180254687
          powers: {beta: 4, aileron: 1}
        - coefficient: 8.376178406404915
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 85.58557354837441
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -54.24421782200369
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -39.509138815000895
          powers: {beta: 5, aileron: 1}
        - coefficient: 51.71645446002205
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 6.458616500581865
          powers: {beta: 6, aileron: 1}
        - coefficient: -9.13533498753302
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -57.79888377528791
          powers: {alpha: 2, aileron: 1}
        - coefficient: 25.64541605084648
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 51.00184750319569
          powers: {beta: 1, aileron: 1}
        - coefficient: -148.16322278866676
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 143.25537979485088
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -45.95160474632168
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -35.90769494989947
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.02368300650120865
          powers: {beta: 2, aileron: 1}
        - coefficient: 350.4831669643506
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -620.4761806169323
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -63.216959554383095
          powers: {beta: 5, aileron: 1}
        - coefficient: -231.3053431357102
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 707.737153773528
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.0038629399757992102
          powers: {aileron: 1}
        - coefficient: 307.6013088520001
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -416.0833303832448
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -346.190343146483
          powers: {beta: 1, aileron: 1}
        - coefficient: 841.1629010496773
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -667.9176430640174
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 171.77020980536906
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 915.9033418195351
          powers: {beta: 3, aileron: 1}
        - coefficient: -2674.843562888783
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2520.0566068796716
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -769.6465902778123
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -747.7175545511565
          powers: {beta: 5, aileron: 1}
        - coefficient: 2616.5129774011198
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2776.332897324179
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 925.487331476267
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 3.2471665776774437
          powers: {aileron: 1}
        - coefficient: -5.626095182114852
          powers: {alpha: 1, aileron: 1}
        - coefficient: 2.4380677107404587
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -501.72406609515144
          powers: {beta: 1, aileron: 1}
        - coefficient: 1245.71720934769
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1024.3252755081203
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 278.489445546408
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.2074210492853785
          powers: {aileron: 1}
        - coefficient: -509.1304524284122
          powers: {beta: 3, aileron: 1}
        - coefficient: 850.7377026840153
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -355.48961112204665
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2771.4465189572065
          powers: {beta: 5, aileron: 1}
        - coefficient: -5897.345870128837
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 4087.20067542963
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -913.2730960041235
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.8993964787497986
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
      name: Cn_rudder-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.09934450738220399
          powers: {rudder: 1}
        - coefficient: 0.06461116331294861
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.08961098435034892
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.08015242889772962
          powers: {rudder: 1}
        - coefficient: 0.06347525236131941
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.15857889803108705
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.2842002128222438
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -1.9960939398558608
          powers: {rudder: 1}
        - coefficient: 0.1995593938374145
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.027106858237360157
          powers: {beta: 2, rudder: 1}
        - coefficient: 11.520123587311806
          powers: {alpha: 1, rudder: 1}
        - coefficient: -79.32771270749588
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.3509728420481704
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.20615669021690394
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.0162145708345898
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -1.1740484386644108
          powers: {beta: 4, rudder: 1}
        - coefficient: 6.934802514279229
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -80.58072398796484
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.07936567123920489
          powers: {beta: 5, rudder: 1}
      - - coefficient: 8.91233801288716
          powers: {rudder: 1}
        - coefficient: 0.8151055948682064
          powers: {beta: 3, rudder: 1}
        - coefficient: -9.351534047504845
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.05868599174496503
          powers: {beta: 2, rudder: 1}
        - coefficient: 4.416141297841314
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.4421178683089253
          powers: {beta: 5, rudder: 1}
        - coefficient: 12.362614248523732
          powers: {beta: 4, rudder: 1}
        - coefficient: -40.76897092024063
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.5163488727452834
          powers: {beta: 1, rudder: 1}
        - coefficient: 1.9851438474952574
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -1.6622837470807128
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -102.98453701801887
          powers: {alpha: 2, rudder: 1}
        - coefficient: 218.86537291870823
          powers: {alpha: 3, rudder: 1}
      - - coefficient: 3.2144844189390214
          powers: {rudder: 1}
        - coefficient: -22.23080702649097
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.420911603732662
          powers: {beta: 3, rudder: 1}
        - coefficient: -22.24006337323114
          powers: {beta: 2, rudder: 1}
        - coefficient: 99.09350866470396
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.8187399016457543
          powers: {beta: 1, rudder: 1}
        - coefficient: 1.6292543735774805
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 29.434174223225163
          powers: {alpha: 2, rudder: 1}
        - coefficient: 32.20692699299583
          powers: {beta: 4, rudder: 1}
        - coefficient: -119.34665681436393
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 117.07580617750187
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.19274217936315455
          powers: {beta: 5, rudder: 1}
        - coefficient: -119.73563751126586
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 9.983319741175709
          powers: {rudder: 1}
        - coefficient: -0.7543585714059053
          powers: {beta: 3, rudder: 1}
        - coefficient: -39.272288611164676
          powers: {alpha: 1, rudder: 1}
        - coefficient: 38.64761179870803
          powers: {alpha: 2, rudder: 1}
        - coefficient: 1.7674063729071576
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 9.773951996937074
          powers: {beta: 2, rudder: 1}
        - coefficient: -2.38534054424699
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.08237854375244757
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.20382856303182123
          powers: {beta: 5, rudder: 1}
        - coefficient: 3.8615804784714864
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -16.347280980262784
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -21.149829223031993
          powers: {rudder: 1}
        - coefficient: 53.33949940330153
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.6581377654874514
          powers: {beta: 3, rudder: 1}
        - coefficient: 35.89774235092478
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.038246877843785394
          powers: {beta: 6, rudder: 1}
        - coefficient: 0.05118788177893601
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -34.05189230408175
          powers: {alpha: 2, rudder: 1}
        - coefficient: -92.51334838087728
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 60.14754746889237
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.9092711578929823
          powers: {beta: 1, rudder: 1}
        - coefficient: -2.775476124402247
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 2.1032510573503793
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -2.151929243550877
          powers: {beta: 5, rudder: 1}
        - coefficient: 2.9199852302772693
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 20.793954329744707
          powers: {beta: 4, rudder: 1}
        - coefficient: -97.1611235181179
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 145.87432284947747
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -71.17911417261186
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -0.8093753471213135
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -5.098435359471238
          powers: {rudder: 1}
        - coefficient: 29.342470844016162
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.0973805058201467
          powers: {beta: 1, rudder: 1}
        - coefficient: -13.486132043168103
          powers: {beta: 2, rudder: 1}
        - coefficient: 17.265685191814796
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 6.218618757183484
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -10.112027236917621
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -1.1624360794044832
          powers: {beta: 3, rudder: 1}
        - coefficient: -4.6924412841808385
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 10.82830611567061
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -6.0485301973696775
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -43.85926625767156
          powers: {alpha: 2, rudder: 1}
        - coefficient: 19.661254911026333
          powers: {alpha: 3, rudder: 1}
        - coefficient: 1.184494575930224
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 110.11364475375395
          powers: {beta: 2, rudder: 1}
        - coefficient: -293.46795960550554
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 260.53668165098725
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -76.94416049310503
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -383.1189906387629
          powers: {beta: 3, rudder: 1}
        - coefficient: 1073.2331886626714
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -1001.3248813746104
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 310.6289833769762
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -155.7656938152769
          powers: {beta: 4, rudder: 1}
        - coefficient: 410.9593739132582
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -360.35257666001496
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 105.02089127369177
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 60.62269466896899
          powers: {beta: 1, rudder: 1}
        - coefficient: -164.58382224166422
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 149.87561343192675
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -45.56694962328379
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 511.7798917852813
          powers: {beta: 5, rudder: 1}
        - coefficient: -1424.972125617215
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 1321.9789700502126
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -408.2701829761409
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -5.893836227281914
          powers: {rudder: 1}
        - coefficient: 9.346798306492413
          powers: {alpha: 1, rudder: 1}
        - coefficient: -3.7046649505190596
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 4.758426687216881
          powers: {beta: 2, rudder: 1}
        - coefficient: 10.542146251564162
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -10.981848267006027
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -170.5894994944964
          powers: {beta: 3, rudder: 1}
        - coefficient: -16.601281146346594
          powers: {beta: 1, rudder: 1}
        - coefficient: 43.198009966705264
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -22.728985236008977
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -32.975708004215015
          powers: {beta: 4, rudder: 1}
        - coefficient: 25.43745192621503
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 453.35509386584783
          powers: {beta: 5, rudder: 1}
        - coefficient: -506.9936525847986
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 127.4645126302831
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 125.57427732161817
          powers: {alpha: 1, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.49979883125292157, -0.023799944345377216]
      scale: 1.0
    - kind: blended
      name: Cn_rudder-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.06807263189104987
          powers: {rudder: 1}
        - coefficient: 0.3806374764278185
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.18182260891694385
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.44174346809816445
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.06408147603948287
          powers: {rudder: 1}
        - coefficient: -0.15931614072872496
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.33059585319670864
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.3423442160349626
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.05098223289267803
          powers: {rudder: 1}
        - coefficient: -0.22482933499000018
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.20820186466884236
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.32550837048151443
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.17262657491954658
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.20870815025390524
          powers: {rudder: 1}
        - coefficient: -0.20068859344501158
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.58783667781296
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.4985575349538347
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.5466101108074068
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.17779501605914982
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.03751803492504912
          powers: {rudder: 1}
        - coefficient: -0.16811539398480269
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.10471980645831906
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.18285467606947112
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.167978102539907
          powers: {rudder: 1}
        - coefficient: 0.28757584073990006
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -12.471234915563159
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.6935136090081968
          powers: {rudder: 1}
        - coefficient: 35.45974775691176
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -25.92019478424415
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -11.308621928408877
          powers: {alpha: 1, rudder: 1}
        - coefficient: 21.730987254007633
          powers: {alpha: 2, rudder: 1}
        - coefficient: -13.014102855131618
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.0699813774674648
          powers: {beta: 6, rudder: 1}
        - coefficient: 0.0589380969905413
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 0.40849374209738665
          powers: {beta: 1, rudder: 1}
        - coefficient: 6.87635252820349
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -23.102042111939802
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 17.86180715621719
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 7.066239779908222
          powers: {beta: 5, rudder: 1}
        - coefficient: -8.108544580439235
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -22.702794985387147
          powers: {beta: 1, rudder: 1}
        - coefficient: 44.58546024965031
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 39.11358167787222
          powers: {beta: 3, rudder: 1}
        - coefficient: -78.25248438698962
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 25.82691966460802
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 14.62500180850533
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -16.84728107250854
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 8.155392184485684
          powers: {rudder: 1}
        - coefficient: -17.008255785602763
          powers: {alpha: 1, rudder: 1}
        - coefficient: 8.911791530026552
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.20878893153814423
          powers: {beta: 4, rudder: 1}
        - coefficient: -5.433190324796686
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -34.70627419273837
          powers: {rudder: 1}
        - coefficient: 79.61860675984059
          powers: {alpha: 1, rudder: 1}
        - coefficient: -60.312503899016995
          powers: {alpha: 2, rudder: 1}
        - coefficient: 15.04261592905682
          powers: {alpha: 3, rudder: 1}
        - coefficient: 31.958965918153243
          powers: {beta: 2, rudder: 1}
        - coefficient: -62.47048938704894
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 36.8172516657045
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -5.848873104789882
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 739.252701765172
          powers: {beta: 3, rudder: 1}
        - coefficient: -2275.446819957643
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 2283.3131675552518
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -994.031485301851
          powers: {beta: 5, rudder: 1}
        - coefficient: 2901.7921997142744
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -2804.4978248472553
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 894.1824330692306
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -746.705973819751
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -100.50604209572042
          powers: {beta: 1, rudder: 1}
        - coefficient: 341.93986752194706
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -365.822043927249
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 124.7170276184718
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 25.676096542369052
          powers: {rudder: 1}
        - coefficient: -40.720126222141026
          powers: {alpha: 1, rudder: 1}
        - coefficient: 16.290147895456467
          powers: {alpha: 2, rudder: 1}
        - coefficient: -58.39698660702038
          powers: {beta: 2, rudder: 1}
        - coefficient: 93.75753293057188
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -38.056871407302495
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -939.3795079903338
          powers: {beta: 5, rudder: 1}
        - coefficient: 923.7641015032049
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -174.32816917873814
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -87.9219617925094
          powers: {beta: 1, rudder: 1}
        - coefficient: 492.9335095567541
          powers: {beta: 3, rudder: 1}
        - coefficient: -342.4849903460636
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -10.845042463986076
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 63.174205867214326
          powers: {alpha: 1, beta: 1, rudder: 1}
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
      name: Cn_rudder+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.06807263191904533
          powers: {rudder: 1}
        - coefficient: 0.38063747640677503
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.18182260894098862
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.4417434681038947
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.06408147590176101
          powers: {rudder: 1}
        - coefficient: 0.15931614067395045
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.3305958532521919
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.3423442160226803
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.05098223352664809
          powers: {rudder: 1}
        - coefficient: 0.22482933512685183
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.20820186444865305
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.325508370506988
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.17262658455170957
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.20870815611579266
          powers: {rudder: 1}
        - coefficient: 0.20068859321171437
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.5878366789701394
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.4985575524940805
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.5466101146563935
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.17779501603224176
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.037518036178656775
          powers: {rudder: 1}
        - coefficient: 0.168115394351751
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.10471980666281377
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.1828546748758157
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.16797809319274248
          powers: {rudder: 1}
        - coefficient: 0.2875758229388622
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 12.471235007998517
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.693513601075849
          powers: {rudder: 1}
        - coefficient: -35.45974800679258
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 25.92019495331237
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -11.308621685803569
          powers: {alpha: 1, rudder: 1}
        - coefficient: 21.730986625263768
          powers: {alpha: 2, rudder: 1}
        - coefficient: -13.014102424461816
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.06998139668927145
          powers: {beta: 6, rudder: 1}
        - coefficient: 0.05893812449609758
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -0.4084933386928419
          powers: {beta: 1, rudder: 1}
        - coefficient: -6.876354358612868
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 23.10204488196253
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -17.861808556172726
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -7.066239791426073
          powers: {beta: 5, rudder: 1}
        - coefficient: 8.108544593670123
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 22.702795645004308
          powers: {beta: 1, rudder: 1}
        - coefficient: -44.585461989391256
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -39.11358155725872
          powers: {beta: 3, rudder: 1}
        - coefficient: 78.25248396876545
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -25.826919187744682
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -14.625001989042133
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 16.847282571369902
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 8.155391792728278
          powers: {rudder: 1}
        - coefficient: -17.008254963759306
          powers: {alpha: 1, rudder: 1}
        - coefficient: 8.911791096851255
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.20878893424355258
          powers: {beta: 4, rudder: 1}
        - coefficient: 5.433189907818009
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -34.7062712297561
          powers: {rudder: 1}
        - coefficient: 79.61859951483021
          powers: {alpha: 1, rudder: 1}
        - coefficient: -60.31249798875019
          powers: {alpha: 2, rudder: 1}
        - coefficient: 15.042614320549616
          powers: {alpha: 3, rudder: 1}
        - coefficient: 31.958973390595332
          powers: {beta: 2, rudder: 1}
        - coefficient: -62.470508682682485
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 36.81726825428141
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -5.848877853046427
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -739.2526998501353
          powers: {beta: 3, rudder: 1}
        - coefficient: 2275.4468152773743
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -2283.313163759119
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 994.0314825519156
          powers: {beta: 5, rudder: 1}
        - coefficient: -2901.7921930069824
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 2804.4978194207883
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -894.1824316138423
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 746.7059727984486
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 100.50604053231571
          powers: {beta: 1, rudder: 1}
        - coefficient: -341.9398636623462
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 365.82204075110224
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -124.71702674728476
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 25.676096868452223
          powers: {rudder: 1}
        - coefficient: -40.72012666690284
          powers: {alpha: 1, rudder: 1}
        - coefficient: 16.29014804717839
          powers: {alpha: 2, rudder: 1}
        - coefficient: -58.39698393719835
          powers: {beta: 2, rudder: 1}
        - coefficient: 93.75752927003843
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -38.05687015233253
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 939.3795102146407
          powers: {beta: 5, rudder: 1}
        - coefficient: -923.764104633409
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 174.3281702792437
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 87.92196178065474
          powers: {beta: 1, rudder: 1}
        - coefficient: -492.9335110247038
          powers: {beta: 3, rudder: 1}
        - coefficient: 342.48499241345684
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 10.845041736608962
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -63.17420585913843
          powers: {alpha: 1, beta: 1, rudder: 1}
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
      name: Cn_rudder+30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      width: 0.08726646259971647
      pieces:
      - - coefficient: -0.09934450706870489
          powers: {rudder: 1}
        - coefficient: -0.06461116332226419
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.08961098439000578
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.0801524433382792
          powers: {rudder: 1}
        - coefficient: -0.06347525231173395
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.15857889802976177
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.2842003018317216
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -1.9960942062129896
          powers: {rudder: 1}
        - coefficient: -0.19955939405987316
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.027106858421933423
          powers: {beta: 2, rudder: 1}
        - coefficient: 11.520123634894711
          powers: {alpha: 1, rudder: 1}
        - coefficient: -79.32772205293773
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.350972849012441
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.2061566902918328
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.0162145784300884
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -1.17404845103486
          powers: {beta: 4, rudder: 1}
        - coefficient: 6.934802436136416
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -80.5807248717525
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 0.07936567123328636
          powers: {beta: 5, rudder: 1}
      - - coefficient: 8.912342227443885
          powers: {rudder: 1}
        - coefficient: -0.8151055878357868
          powers: {beta: 3, rudder: 1}
        - coefficient: -9.351557598820467
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.05868598866716244
          powers: {beta: 2, rudder: 1}
        - coefficient: 4.416141321605438
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.44211786831955413
          powers: {beta: 5, rudder: 1}
        - coefficient: 12.362614568591628
          powers: {beta: 4, rudder: 1}
        - coefficient: -40.76897217358636
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.516348866831067
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.9851438275355398
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 1.6622837246498323
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -102.98448878988395
          powers: {alpha: 2, rudder: 1}
        - coefficient: 218.8653362652539
          powers: {alpha: 3, rudder: 1}
      - - coefficient: 3.214484381353076
          powers: {rudder: 1}
        - coefficient: -22.23080670898004
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.4209116018499793
          powers: {beta: 3, rudder: 1}
        - coefficient: -22.240063450233237
          powers: {beta: 2, rudder: 1}
        - coefficient: 99.09350899914664
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.8187398959134993
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.6292543622260391
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 29.434173778322066
          powers: {alpha: 2, rudder: 1}
        - coefficient: 32.20692868468497
          powers: {beta: 4, rudder: 1}
        - coefficient: -119.34666388026672
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 117.07581407667402
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 0.19274217935562668
          powers: {beta: 5, rudder: 1}
        - coefficient: -119.73563788690235
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 9.983319803268673
          powers: {rudder: 1}
        - coefficient: 0.7543585596604199
          powers: {beta: 3, rudder: 1}
        - coefficient: -39.272288796620956
          powers: {alpha: 1, rudder: 1}
        - coefficient: 38.647611943356694
          powers: {alpha: 2, rudder: 1}
        - coefficient: -1.767406351652216
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 9.773951986571351
          powers: {beta: 2, rudder: 1}
        - coefficient: -2.385340884807166
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.08237854352573988
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.20382856303721109
          powers: {beta: 5, rudder: 1}
        - coefficient: 3.8615809964527825
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -16.347280952026882
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -21.14982924253426
          powers: {rudder: 1}
        - coefficient: 53.33949944868442
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.6581377817686803
          powers: {beta: 3, rudder: 1}
        - coefficient: 35.89774188778595
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.038246877396704654
          powers: {beta: 6, rudder: 1}
        - coefficient: 0.0511878811787931
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -34.05189233045318
          powers: {alpha: 2, rudder: 1}
        - coefficient: -92.51334708557614
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 60.14754655502001
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.9092711751154471
          powers: {beta: 1, rudder: 1}
        - coefficient: 2.775476178758076
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -2.1032510999705396
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 2.151929243459639
          powers: {beta: 5, rudder: 1}
        - coefficient: -2.9199852301455267
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 20.793955049543374
          powers: {beta: 4, rudder: 1}
        - coefficient: -97.16112694014954
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 145.87432798100573
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -71.17911664898448
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 0.8093753690622223
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -5.098435445604136
          powers: {rudder: 1}
        - coefficient: 29.342471123446604
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.09738073876542097
          powers: {beta: 1, rudder: 1}
        - coefficient: -13.486129760616494
          powers: {beta: 2, rudder: 1}
        - coefficient: 17.265678663435185
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 6.218624979296813
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -10.112029211241502
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 1.162436051610453
          powers: {beta: 3, rudder: 1}
        - coefficient: 4.692440571533087
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -10.828305374493413
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 6.048529934669396
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -43.85926656067152
          powers: {alpha: 2, rudder: 1}
        - coefficient: 19.66125502086516
          powers: {alpha: 3, rudder: 1}
        - coefficient: -1.1844945455380014
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 110.11363848726009
          powers: {beta: 2, rudder: 1}
        - coefficient: -293.4679436766378
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 260.53666817950136
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -76.94415670235101
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 383.11898658832024
          powers: {beta: 3, rudder: 1}
        - coefficient: -1073.233178583752
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 1001.3248730220923
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -310.6289810717814
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -155.76568266559138
          powers: {beta: 4, rudder: 1}
        - coefficient: 410.9593453574733
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -360.3525523372976
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 105.02088438338792
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -60.622692661640556
          powers: {beta: 1, rudder: 1}
        - coefficient: 164.5838172333877
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -149.87560926719365
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 45.56694846903892
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -511.77989310914
          powers: {beta: 5, rudder: 1}
        - coefficient: 1424.9721291407188
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1321.9789731699848
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 408.270183895131
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -5.893836246613742
          powers: {rudder: 1}
        - coefficient: 9.346798337257141
          powers: {alpha: 1, rudder: 1}
        - coefficient: -3.704664962747464
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 4.758426645253931
          powers: {beta: 2, rudder: 1}
        - coefficient: 10.542146259782811
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -10.981848253093268
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 170.5894994630349
          powers: {beta: 3, rudder: 1}
        - coefficient: 16.601281347016815
          powers: {beta: 1, rudder: 1}
        - coefficient: -43.198010235406144
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 22.728985325959083
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -32.97570785874952
          powers: {beta: 4, rudder: 1}
        - coefficient: 25.43745182696458
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -453.3550949813371
          powers: {beta: 5, rudder: 1}
        - coefficient: 506.99365412759397
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -127.46451316375816
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -125.57427730019181
          powers: {alpha: 1, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.023799944345377216, 0.49979883125292157]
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
