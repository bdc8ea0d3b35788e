# NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF (surface increments as ramps between the table breakpoints, compact blend weights), alpha -5..85 deg, beta +-45 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py gtm   (about 56 s)
# Identified from the reference table model 'gtm-tables' (data in ../shared/data,
# not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward
# selection, fewest terms meeting an error budget per part); parts the stall makes too
# nonlinear for one polynomial are blended in alpha with weights of compact support (two
# pieces count at any alpha; pieces fitted in alpha-c_i).
# Increments of elevator, aileron, rudder: one part per table breakpoint (label
# surface+-deg): a function of (alpha, beta) times the deflection held to 0..it
# (aileron, rudder: the tables are mirror-symmetric; the positive corner is fitted,
# the negative one is its mirror image, label surface+-deg).
# Plan: budget 2.5 % per part (ramp corners 1.8 %, caps 10 terms per piece),
#   budgets (%): CX.static 0.8, CZ.static 0.15, Cm.static 0.12, CY.static 1, Cl.static 1,
#   Cn.static 1, CX.q_hat 0.5, CZ.q_hat 0.3, Cm.q_hat 0.3, Cm.elevator-10 0.6, Cm.elevator+10 0.6,
#   CZ.elevator-10 0.5, CZ.elevator+10 0.6, CZ.elevator-20 0.5, CZ.elevator-30 0.5, Cm.elevator-20
#   0.35, Cm.elevator-30 0.4, CZ.aileron+-10 0.35, CZ.aileron+-20 0.8, Cm.aileron+-10 0.6,
#   Cm.aileron+-20 1, Cl.aileron+-10 2, Cl.aileron+-20 3, CZ.rudder+-10 0.6, Cm.rudder+-10 1,
#   Cn.rudder+-10 2.5, Cn.rudder+-30 2, Cn.aileron+-10 2.5, Cn.aileron+-20 2.5, Cl.p_hat 1,
#   Cl.r_hat 1, Cn.p_hat 1, Cn.r_hat 1, CY.p_hat 1, CY.r_hat 1, CX.elevator 3, CZ.elevator 1,
#   Cm.elevator 1.2, CX.aileron 4.5, CX.rudder 4.5, CY.aileron 4, CY.rudder 4, CZ.aileron 3,
#   CZ.rudder 3, Cl.aileron 3.5, Cl.rudder 3.5, Cm.aileron 3, Cm.rudder 3, Cn.aileron 3.5,
#   Cn.rudder 3.5; piece caps: Cn.aileron 12, Cn.rudder 20, CY.rudder 12; below alpha 33 deg, of
#   the corner budget: CY.aileron 0.3, Cn.rudder 0.7; always blended in alpha: Cn
# Validity box (rad; rates non-dimensional): alpha [-0.08727, 1.484], beta [-0.7854, 0.7854], p_hat [-0.107, 0.107], q_hat [-0.0075, 0.0075], r_hat [-0.112, 0.112], elevator [-0.5236, 0.3491], aileron [-0.3491, 0.3491], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 7.60 %, 651 terms, cond 375  (static:b140, elevator-30:b68, elevator-20:b69, elevator-10:b37, elevator+10:b17, elevator+20:p5, aileron+-10:b70, aileron+-20:b66, rudder+-10:b49, rudder+-30:b49, q_hat:b81)
#   CY: 4.26 %, 460 terms, cond 6227  (static:b41, aileron+-10:b122, aileron+-20:b127, rudder+-10:b59, rudder+-30:p37, p_hat:b33, r_hat:b41)
#   CZ: 1.19 %, 767 terms, cond 5823  (static:b132, elevator-30:b89, elevator-20:b84, elevator-10:p22, elevator+10:p30, elevator+20:p9, aileron+-10:b158, aileron+-20:b124, rudder+-10:p47, rudder+-30:b27, q_hat:b45)
#   Cl: 5.69 %, 453 terms, cond 77674  (static:b73, aileron+-10:b132, aileron+-20:p47, rudder+-10:p22, rudder+-30:p26, p_hat:b77, r_hat:b76)
#   Cm: 2.75 %, 1102 terms, cond 18183  (static:b140, elevator-30:b100, elevator-20:b100, elevator-10:b98, elevator+10:b98, elevator+20:b89, aileron+-10:b188, aileron+-20:b174, rudder+-10:p48, rudder+-30:p27, q_hat:b40)
#   Cn: 4.20 %, 879 terms, cond 2017  (static:b107, aileron+-10:b137, aileron+-20:b132, rudder+-10:b136, rudder+-30:b191, p_hat:b91, r_hat:b85)
# Damage increments (fraction parameter damage.<name>), identified over alpha -5..30 deg, beta +-15 deg (inputs held there); rms error of each
# case's total increment there, % of the rms coefficient (its share):
#   rudder: CX 2.95 (16.5), CY 5.58 (43.3), CZ 0.98 (1.0), Cl 2.60 (20.4), Cm 1.46 (4.5), Cn 3.07 (80.7)
#   vertical_tail: CX 2.61 (21.6), CY 2.33 (62.4), CZ 1.38 (1.4), Cl 2.38 (31.8), Cm 1.85 (5.6), Cn 3.36 (119.9)
#   left_outboard_flap: CX 2.85 (12.8), CY 1.52 (2.4), CZ 1.43 (5.8), Cl 2.13 (35.8), Cm 1.41 (5.8), Cn 1.74 (4.4)
#   left_wingtip: CX 5.15 (19.3), CY 2.00 (5.8), CZ 1.44 (6.0), Cl 3.39 (60.5), Cm 2.20 (9.3), Cn 2.02 (3.2)
#   left_elevator: CX 14.92 (22.0), CY 1.09 (1.6), CZ 1.85 (5.7), Cl 1.42 (3.6), Cm 2.04 (37.7), Cn 1.29 (4.2)
#   left_stabilizer: CX 4.47 (17.4), CY 1.17 (2.7), CZ 1.99 (9.0), Cl 1.46 (13.0), Cm 2.11 (57.9), Cn 1.55 (7.0)
#   (842 terms in all damage increments)
# Trims vs the tables (38 of 40 cases trimmed on both, level/climb/turn 56-120 ft/s): max |d alpha| 0.52 deg, thrust 7.0 %,
#   elevator 1.50 deg; eigenvalue error |dl|/(|l|+0.05) median 3.9 %, 90th percentile 16.0 %.
# Level branch in V from 100 ft/s (tables / model): thrust limit 73.08 / 73.30 ft/s; end 50.94 / 52.98 ft/s
# Total 4312 terms. Mass, geometry, effectors and engines as in the reference
# model; sign conventions and limits as there (see its provenance).
schema: upsetlab.aircraft/1
name: gtm
description: NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF (surface increments
  as ramps between the table breakpoints, compact blend weights)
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
      centered: true
      pieces:
      - - coefficient: -0.017587507685274527
          powers: {}
        - coefficient: 0.051553544694831144
          powers: {beta: 2}
        - coefficient: 41.44036618256934
          powers: {alpha: 3}
        - coefficient: -3.783397860460258
          powers: {alpha: 2}
        - coefficient: 0.38850637909035834
          powers: {alpha: 1, beta: 2}
        - coefficient: -2.757101704271182
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.06848910950875163
          powers: {alpha: 1}
      - - coefficient: -0.022857805068165413
          powers: {}
        - coefficient: 0.10610777147970336
          powers: {beta: 2}
        - coefficient: 0.26561478024214746
          powers: {alpha: 1}
        - coefficient: 2.623284558602925
          powers: {alpha: 2}
        - coefficient: -4.424490798619974
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.5724440268946486
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.054869308322853354
          powers: {beta: 4}
        - coefficient: -12.248020234035685
          powers: {alpha: 3, beta: 4}
        - coefficient: 0.6038984423116553
          powers: {alpha: 2, beta: 4}
        - coefficient: 0.8802130051393304
          powers: {alpha: 1, beta: 4}
        - coefficient: 7.0291266796499166
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.014225357854601679
          powers: {alpha: 2, beta: 1}
        - coefficient: -0.23594070889925958
          powers: {alpha: 3, beta: 1}
        - coefficient: -22.80050461188537
          powers: {alpha: 3}
      - - coefficient: 0.490273201219406
          powers: {alpha: 1}
        - coefficient: 0.05501134781363342
          powers: {beta: 2}
        - coefficient: 13.02256985008327
          powers: {alpha: 2}
        - coefficient: -0.9150014933626804
          powers: {alpha: 1, beta: 2}
        - coefficient: 150.90005157160164
          powers: {alpha: 3}
        - coefficient: 7.010070258683976
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.0004014173439054798
          powers: {}
        - coefficient: -0.03288767763798869
          powers: {beta: 4}
        - coefficient: 0.002381902153046801
          powers: {beta: 1}
        - coefficient: 0.05832586830260646
          powers: {alpha: 1, beta: 1}
        - coefficient: -6.840385079328943
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.7310898565894369
          powers: {alpha: 3, beta: 1}
        - coefficient: -276.0208294183466
          powers: {alpha: 3, beta: 2}
        - coefficient: 614.1237087161225
          powers: {alpha: 3, beta: 4}
      - - coefficient: 0.028768865048034487
          powers: {}
        - coefficient: 0.8495492149585299
          powers: {alpha: 1}
        - coefficient: -1.6706666166621666
          powers: {alpha: 1, beta: 2}
        - coefficient: -15.428263528220423
          powers: {alpha: 2}
        - coefficient: 0.0037535375550372062
          powers: {beta: 1}
        - coefficient: -0.027198582338334134
          powers: {beta: 4}
        - coefficient: -27.502715516629202
          powers: {alpha: 2, beta: 3}
        - coefficient: -1071.1664066439628
          powers: {alpha: 3}
        - coefficient: 0.21129261132945185
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.4211191436988268
          powers: {alpha: 1, beta: 3}
        - coefficient: 10.445111431016818
          powers: {alpha: 2, beta: 1}
        - coefficient: 1104.6733322468262
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.613656570624763
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.01294531596005215
          powers: {beta: 2}
      - - coefficient: 0.061962404879600426
          powers: {}
        - coefficient: 0.5941534314279399
          powers: {alpha: 1}
        - coefficient: -19.523399222372287
          powers: {alpha: 2}
        - coefficient: -0.04811296649103583
          powers: {beta: 2}
        - coefficient: -391.8690871564368
          powers: {alpha: 3}
        - coefficient: -10.130504349254755
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.6319120580770956
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.013981792828509093
          powers: {beta: 1}
        - coefficient: -0.02237123826405507
          powers: {beta: 3}
        - coefficient: 0.450724724046728
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.9001862750557347
          powers: {alpha: 1, beta: 3}
        - coefficient: 48.82752973867305
          powers: {alpha: 2, beta: 4}
        - coefficient: 1065.7810148486449
          powers: {alpha: 3, beta: 2}
        - coefficient: -259.8068470881614
          powers: {alpha: 3, beta: 1}
      - - coefficient: 0.05014201820390258
          powers: {}
        - coefficient: -0.8718429493485076
          powers: {alpha: 1}
        - coefficient: 35.22439630631602
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.02634254774840831
          powers: {beta: 4}
        - coefficient: -4.470191304886
          powers: {alpha: 2}
        - coefficient: 319.1359976215524
          powers: {alpha: 3}
        - coefficient: 1.2717258554147446
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.027965409398817035
          powers: {beta: 1}
        - coefficient: -0.05007900948803437
          powers: {beta: 3}
        - coefficient: -5.612296140004325
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.2042848062898932
          powers: {alpha: 1, beta: 1}
        - coefficient: -2539.689910545176
          powers: {alpha: 3, beta: 6}
        - coefficient: -0.01791749835239523
          powers: {beta: 2}
        - coefficient: -24.41977292079641
          powers: {alpha: 2, beta: 1}
      - - coefficient: 0.02321924014337524
          powers: {}
        - coefficient: -0.5811761789998309
          powers: {alpha: 1}
        - coefficient: 1.3322576090792349
          powers: {alpha: 1, beta: 2}
        - coefficient: 4.069195218267364
          powers: {alpha: 2}
        - coefficient: -1.0439439032721898
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.048433888716250255
          powers: {beta: 2}
        - coefficient: -0.07956538913675325
          powers: {beta: 4}
        - coefficient: -0.14250008700647943
          powers: {alpha: 1, beta: 1}
        - coefficient: 6.295107263422779
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.2725464431497731
          powers: {alpha: 1, beta: 5}
      - - coefficient: 0.12278690472828166
          powers: {beta: 2}
        - coefficient: -0.379228195476545
          powers: {alpha: 1}
        - coefficient: 0.0044778276560314785
          powers: {}
        - coefficient: -0.16051411263356288
          powers: {beta: 4}
        - coefficient: 0.7826282926292418
          powers: {alpha: 1, beta: 2}
        - coefficient: 3.8558242124584208
          powers: {alpha: 2}
      - - coefficient: 0.14333115544507044
          powers: {beta: 2}
        - coefficient: -0.06431445107393055
          powers: {alpha: 1}
        - coefficient: -0.008232073841228567
          powers: {}
        - coefficient: 1.2362110348703745
          powers: {alpha: 2}
        - coefficient: -0.1468235564105159
          powers: {beta: 4}
        - coefficient: -4.001997534260449
          powers: {alpha: 3}
        - coefficient: 0.7713533023424546
          powers: {alpha: 1, beta: 6}
        - coefficient: -4.853632872782284
          powers: {alpha: 2, beta: 2}
      - - coefficient: 0.09376592640197905
          powers: {beta: 2}
        - coefficient: -0.007037593279724545
          powers: {}
        - coefficient: -0.054980019580766246
          powers: {beta: 4}
        - coefficient: 0.04517099701092042
          powers: {alpha: 1}
        - coefficient: -0.6947678485033866
          powers: {alpha: 1, beta: 2}
        - coefficient: 1.1634928428548714
          powers: {alpha: 1, beta: 4}
      - - coefficient: 0.06975333238998668
          powers: {beta: 2}
        - coefficient: -0.0043533321849250906
          powers: {}
        - coefficient: 0.014464398038648308
          powers: {alpha: 1}
        - coefficient: -0.11258867527966648
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.024448475447100236
          powers: {beta: 4}
      - - coefficient: 0.43214441307320867
          powers: {alpha: 3}
        - coefficient: 0.0841792048635922
          powers: {beta: 2}
        - coefficient: 0.001232133348222506
          powers: {}
        - coefficient: 0.04986212800249914
          powers: {alpha: 1}
        - coefficient: 0.20185180020930132
          powers: {alpha: 2}
        - coefficient: -0.12135927256878705
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.09106167692145542
          powers: {beta: 4}
      - - coefficient: 0.029450566022082007
          powers: {}
        - coefficient: 0.17721141707548382
          powers: {alpha: 1}
        - coefficient: -0.3808451749064198
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.05202803460242688
          powers: {alpha: 2}
        - coefficient: -0.43881388916087777
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.4770013051445397
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.7235540015149949
          powers: {alpha: 3}
        - coefficient: 0.02770770342230432
          powers: {beta: 2}
        - coefficient: -0.0324627879013638
          powers: {beta: 4}
      - - coefficient: 0.0701057524307601
          powers: {}
        - coefficient: 0.18393503655112325
          powers: {alpha: 1}
        - coefficient: -0.028556476237085262
          powers: {beta: 2}
        - coefficient: -0.1949690117885276
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.2573405907627266
          powers: {alpha: 2}
        - coefficient: -0.25452977688323697
          powers: {alpha: 3}
        - coefficient: 0.08199382038447117
          powers: {alpha: 1, beta: 4}
      - - coefficient: 0.12414106497709623
          powers: {}
        - coefficient: 0.24205554730199044
          powers: {alpha: 1}
        - coefficient: -0.09378054856828465
          powers: {beta: 2}
        - coefficient: -0.20055789031496982
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.03322527497202754
          powers: {beta: 4}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_elevator-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.08206040377374099
          powers: {elevator: 1}
        - coefficient: -0.010483961267349934
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.10504620651113442
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.50696943406174
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 0.08184299964513277
          powers: {elevator: 1}
        - coefficient: 0.46939717845361223
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.642663190548023
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.01412155145868625
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.17868321805043713
          powers: {beta: 6, elevator: 1}
        - coefficient: -2.657860381773461
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: 0.05147788033497637
          powers: {elevator: 1}
        - coefficient: -0.3877909389450712
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.5900043355109668
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 70.15847589601664
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.17193404476479093
          powers: {beta: 6, elevator: 1}
        - coefficient: 0.3583360894644242
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: 0.04408873716219302
          powers: {elevator: 1}
        - coefficient: -2.2485019121081375
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.07957225903178222
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.15938688613228674
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.061042156896706466
          powers: {elevator: 1}
        - coefficient: -0.6981758809009827
          powers: {beta: 6, elevator: 1}
        - coefficient: -3.4637114700271296
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1.3522302960533432
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 0.06443938104051568
          powers: {elevator: 1}
        - coefficient: -1.0734946140478103
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.7130670891929054
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.1564776262956633
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.045846896135033455
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.09995641234740725
          powers: {beta: 3, elevator: 1}
      - - coefficient: 0.07992655725470872
          powers: {elevator: 1}
        - coefficient: 0.18790171687686902
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.650453463991091
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.027239923909092533
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.043953520417368296
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.09528677958648249
          powers: {beta: 3, elevator: 1}
        - coefficient: 5.571259941679814
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.2829241548744121
          powers: {beta: 4, elevator: 1}
      - - coefficient: 1.3739622884454599
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.0917960248740304
          powers: {elevator: 1}
        - coefficient: -5.687747505102918
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.11819321321914991
          powers: {alpha: 1, elevator: 1}
        - coefficient: -102.98932575264433
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.09875476708253123
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.21050625605325937
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.5124756657707111
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.2850639472469783
          powers: {beta: 4, elevator: 1}
        - coefficient: 234.82258735606746
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -0.18946896769938557
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.10061596150923383
          powers: {elevator: 1}
        - coefficient: 0.49324636040402964
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.2779481035268576
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.7409240358804687
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.5997981171101208
          powers: {alpha: 3, elevator: 1}
        - coefficient: -3.0296290946889
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.6713286263523711
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.920697174333996
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.04758083429815526
          powers: {beta: 5, elevator: 1}
      - - coefficient: 0.5666973428526415
          powers: {elevator: 1}
        - coefficient: -0.34396701168136584
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 2.0401768222453796
          powers: {alpha: 1, elevator: 1}
        - coefficient: -28.71217962676274
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.8307071551470201
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.3726532963037017
          powers: {beta: 4, elevator: 1}
        - coefficient: 14.649520626000477
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.18099041464462498
          powers: {beta: 5, elevator: 1}
        - coefficient: 123.46654182453425
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 1.020697554493381
          powers: {alpha: 1, beta: 4, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_elevator-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.034126086920574894
          powers: {elevator: 1}
        - coefficient: -0.2580326401540369
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.3204920221177874
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.6188003812754702
          powers: {beta: 6, elevator: 1}
        - coefficient: -7.128433673391015
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.055968673524947034
          powers: {elevator: 1}
        - coefficient: -3.3039922676364566
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1.4029591648130824
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2616125694580687
          powers: {beta: 6, elevator: 1}
        - coefficient: -8.616274595062317
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: -0.03713191341725376
          powers: {elevator: 1}
        - coefficient: 0.1950697507167528
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.154503920086213
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -82.02050009485505
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.075126195028022
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 10.851213106831024
          powers: {alpha: 2, elevator: 1}
        - coefficient: -49.01157744336066
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 6.15576413174192
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.026392194117258554
          powers: {elevator: 1}
        - coefficient: -0.500698125977412
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.11972203615549368
          powers: {beta: 2, elevator: 1}
        - coefficient: -33.09646250265796
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.08455284121446473
          powers: {elevator: 1}
        - coefficient: 0.970537485908832
          powers: {beta: 4, elevator: 1}
        - coefficient: 7.726834399245699
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.044962517558184555
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.3559487184760695
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.09232081847459034
          powers: {elevator: 1}
        - coefficient: 1.8355177864850776
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.229416467295941
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.33677983259643884
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.20869295293170068
          powers: {beta: 2, elevator: 1}
      - - coefficient: -2.136188963084565
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.11740150163818266
          powers: {elevator: 1}
        - coefficient: 7.7572850147883825
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -3.871694321746538
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.011868951819104
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.42370892210964406
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.4178728490163188
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.03452838108743731
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.11579643441322744
          powers: {elevator: 1}
        - coefficient: -0.11123185689344112
          powers: {alpha: 1, elevator: 1}
        - coefficient: -13.12312351680033
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.6710663031224754
          powers: {alpha: 2, elevator: 1}
        - coefficient: 4.948040916643342
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.0252165444225632
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.641257697836488
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 10.273879233596915
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 85.96372679638382
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -50.98158727709497
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.1813002769757039
          powers: {elevator: 1}
        - coefficient: -1.3029259507578377
          powers: {alpha: 1, elevator: 1}
        - coefficient: -7.254712453203025
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.06457561046043446
          powers: {beta: 5, elevator: 1}
        - coefficient: -15.119622041744893
          powers: {alpha: 3, elevator: 1}
        - coefficient: 6.060320821786452
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.5903924653481036
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.150563532710809
          powers: {beta: 2, elevator: 1}
        - coefficient: 31.02612287609785
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 47.48132668623286
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.2559616147451071
          powers: {elevator: 1}
        - coefficient: -4.540212386661947
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.268481534628566
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.228702866982329
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 4.5922472701245445
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.7541125231346915
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.3312074295675944
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.4834144708844274
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.31438779262983546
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
      blend: compact
      hold: rational
    - kind: blended
      name: CX_elevator-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.08599149285138458
          powers: {elevator: 1}
        - coefficient: 0.5075989618478955
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.32005713072314806
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.02482099588625203
          powers: {elevator: 1}
      - - coefficient: 0.15673347058100012
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.0443430081467701
          powers: {elevator: 1}
        - coefficient: -0.2099312414826143
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.3774963701562409
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.236928742615454
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 0.09985514318075968
          powers: {elevator: 1}
        - coefficient: -0.4925043102646605
          powers: {beta: 2, elevator: 1}
        - coefficient: -8.769654880696518
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.10888276415692358
          powers: {elevator: 1}
        - coefficient: -0.667462208315382
          powers: {beta: 2, elevator: 1}
        - coefficient: -7.6972030814799135
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.11902109435477419
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.10320021200883481
          powers: {elevator: 1}
        - coefficient: -1.6428081264814696
          powers: {beta: 4, elevator: 1}
        - coefficient: -4.1966358462229705
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.17092976898851026
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.10460321085556147
          powers: {elevator: 1}
        - coefficient: -2.3294878830848673
          powers: {beta: 4, elevator: 1}
        - coefficient: -5.586772560605068
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.21701904909746703
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.17367798681531457
          powers: {elevator: 1}
        - coefficient: 0.8299699449467177
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.673370727792213
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.8450813958803858
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.466088762535783
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 9.857137464170519
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.36961177765704945
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.8581009427965887
          powers: {elevator: 1}
        - coefficient: 3.3832653861574906
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.0689920518167453
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.2589772982577094
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.4083061546754676
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.969743516157929
          powers: {beta: 2, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_elevator+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.05551137953865396
          powers: {elevator: 1}
      - - coefficient: 0.06097524338157344
          powers: {elevator: 1}
      - - coefficient: 0.05306422811246334
          powers: {elevator: 1}
      - - coefficient: 0.04093435749452265
          powers: {elevator: 1}
      - - coefficient: 0.06428234020877492
          powers: {elevator: 1}
      - - coefficient: 0.05017973100937634
          powers: {elevator: 1}
        - coefficient: 0.8841634291417193
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.04518265790093714
          powers: {elevator: 1}
        - coefficient: 0.5135774454913906
          powers: {beta: 4, elevator: 1}
      - - coefficient: 0.4288007746560415
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.2549310143284103
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.021992971063344892
          powers: {elevator: 1}
      - - coefficient: -1.028630678518448
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.36639117013484407
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.3392884744047935
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.03897837726332964
          powers: {elevator: 1}
        - coefficient: 0.14191383228476948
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
      blend: compact
      hold: rational
    - kind: polynomial
      name: CX_elevator+20
      terms:
      - coefficient: -0.06440627874724589
        powers: {elevator: 1}
      - coefficient: 0.9302047907989599
        powers: {alpha: 1, beta: 6, elevator: 1}
      - coefficient: 3.46888829223413
        powers: {alpha: 4, beta: 6, elevator: 1}
      - coefficient: -0.5745228247729365
        powers: {alpha: 7, beta: 6, elevator: 1}
      - coefficient: -4.243202824916973
        powers: {alpha: 2, beta: 6, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      hold: rational
    - kind: blended
      name: CX_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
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
      - - coefficient: 0.25185277520141147
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.20240618718289333
          powers: {beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 9.18193643587503
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.06786413631084451
          powers: {aileron: 1}
        - coefficient: -59.234755098672025
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.7122937106445942
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.05813234178980078
          powers: {aileron: 1}
        - coefficient: -0.8493970463948861
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.022814376186006215
          powers: {aileron: 1}
      - - coefficient: 0.022990877736347604
          powers: {aileron: 1}
      - - coefficient: 1.286413270640144
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.04611404450059987
          powers: {aileron: 1}
      - - coefficient: 110.0137943661228
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 258.54805166720905
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -20.935420811513403
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.2149704852079969
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.26464808005896356
          powers: {alpha: 1, aileron: 1}
        - coefficient: 47.55986258960143
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 31.13963448033201
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.257813521155356
          powers: {beta: 2, aileron: 1}
        - coefficient: -186.6172227182961
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.2512382117851382
          powers: {alpha: 1, aileron: 1}
        - coefficient: -6.023720241759626
          powers: {alpha: 2, aileron: 1}
        - coefficient: 77.31018236592352
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.885219824654885
          powers: {beta: 4, aileron: 1}
        - coefficient: -169.67986529977682
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 475.16413603332387
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -40.06168998394185
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.5161500726561696
          powers: {aileron: 1}
        - coefficient: -30.973217919154802
          powers: {alpha: 2, aileron: 1}
        - coefficient: -14.72820105252136
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -630.8272872922757
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -32.78154993049283
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 27.50733272291053
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -212.28516263526055
          powers: {alpha: 3, aileron: 1}
        - coefficient: 4.760477821791806
          powers: {beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -9.18193643587503
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.06786413631084451
          powers: {aileron: 1}
        - coefficient: 59.234755098672025
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.7122937106445942
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.05813234178980078
          powers: {aileron: 1}
        - coefficient: 0.8493970463948861
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.022814376186006215
          powers: {aileron: 1}
      - - coefficient: -0.022990877736347604
          powers: {aileron: 1}
      - - coefficient: -1.286413270640144
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.04611404450059987
          powers: {aileron: 1}
      - - coefficient: -110.0137943661228
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -258.54805166720905
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 20.935420811513403
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.2149704852079969
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.26464808005896356
          powers: {alpha: 1, aileron: 1}
        - coefficient: -47.55986258960143
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -31.13963448033201
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.257813521155356
          powers: {beta: 2, aileron: 1}
        - coefficient: 186.6172227182961
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.2512382117851382
          powers: {alpha: 1, aileron: 1}
        - coefficient: 6.023720241759626
          powers: {alpha: 2, aileron: 1}
        - coefficient: -77.31018236592352
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.885219824654885
          powers: {beta: 4, aileron: 1}
        - coefficient: 169.67986529977682
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -475.16413603332387
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 40.06168998394185
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.5161500726561696
          powers: {aileron: 1}
        - coefficient: 30.973217919154802
          powers: {alpha: 2, aileron: 1}
        - coefficient: 14.72820105252136
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 630.8272872922757
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 32.78154993049283
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -27.50733272291053
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 212.28516263526055
          powers: {alpha: 3, aileron: 1}
        - coefficient: -4.760477821791806
          powers: {beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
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
      - - coefficient: -0.17625170398898296
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.1991347079475699
          powers: {beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -2.456928901069138
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.03809815164938512
          powers: {aileron: 1}
        - coefficient: -0.36541277454905413
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.02630056921085496
          powers: {aileron: 1}
        - coefficient: 0.4743252818709025
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.010885234547976078
          powers: {aileron: 1}
      - - coefficient: -0.016447153274379775
          powers: {aileron: 1}
      - - coefficient: -0.018890184440300307
          powers: {aileron: 1}
      - - coefficient: -0.0412035228925702
          powers: {aileron: 1}
      - - coefficient: 0.522254404915533
          powers: {alpha: 2, aileron: 1}
        - coefficient: -721.1078797653666
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -2.7259736155429066
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.30574314215651793
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1282.8693040767125
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -1.299655858732257
          powers: {beta: 2, aileron: 1}
        - coefficient: 131.26929231587425
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -6.414250189080898
          powers: {alpha: 2, aileron: 1}
        - coefficient: -869.1068344186009
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 24.748059953156258
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -202.03964321550623
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 641.3209572188591
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.41060630748292937
          powers: {alpha: 1, aileron: 1}
        - coefficient: -17.526035373662236
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1.5227125056977557
          powers: {beta: 4, aileron: 1}
      - - coefficient: 5.511895298881595
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.09922601589162464
          powers: {aileron: 1}
        - coefficient: 147.20132759357196
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 46.71189434853536
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.11957820309740808
          powers: {alpha: 2, aileron: 1}
        - coefficient: -16.9439495564504
          powers: {beta: 6, aileron: 1}
        - coefficient: -36.90895195910241
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -122.78508975080062
          powers: {alpha: 1, beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 2.456928901069138
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.03809815164938512
          powers: {aileron: 1}
        - coefficient: 0.36541277454905413
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.02630056921085496
          powers: {aileron: 1}
        - coefficient: -0.4743252818709025
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.010885234547976078
          powers: {aileron: 1}
      - - coefficient: 0.016447153274379775
          powers: {aileron: 1}
      - - coefficient: 0.018890184440300307
          powers: {aileron: 1}
      - - coefficient: 0.0412035228925702
          powers: {aileron: 1}
      - - coefficient: -0.522254404915533
          powers: {alpha: 2, aileron: 1}
        - coefficient: 721.1078797653666
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 2.7259736155429066
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.30574314215651793
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1282.8693040767125
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 1.299655858732257
          powers: {beta: 2, aileron: 1}
        - coefficient: -131.26929231587425
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 6.414250189080898
          powers: {alpha: 2, aileron: 1}
        - coefficient: 869.1068344186009
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -24.748059953156258
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 202.03964321550623
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -641.3209572188591
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.41060630748292937
          powers: {alpha: 1, aileron: 1}
        - coefficient: 17.526035373662236
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1.5227125056977557
          powers: {beta: 4, aileron: 1}
      - - coefficient: -5.511895298881595
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.09922601589162464
          powers: {aileron: 1}
        - coefficient: -147.20132759357196
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -46.71189434853536
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.11957820309740808
          powers: {alpha: 2, aileron: 1}
        - coefficient: 16.9439495564504
          powers: {beta: 6, aileron: 1}
        - coefficient: 36.90895195910241
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 122.78508975080062
          powers: {alpha: 1, beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, -0.016622183352326948]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 14.733770977780562
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 45.43548076131537
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -0.15325292103616392
          powers: {beta: 1, rudder: 1}
      - - coefficient: 2.2258113967006774
          powers: {beta: 1, rudder: 1}
        - coefficient: 13.778161606951363
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 15.070775408645604
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1.1621735167089657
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
      blend: compact
      hold: rational
    - kind: blended
      name: CX_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.039221707389720695
          powers: {rudder: 1}
      - - coefficient: 0.043982040771949754
          powers: {rudder: 1}
      - - coefficient: 0.053794715795071
          powers: {rudder: 1}
      - - coefficient: 0.04193180667411221
          powers: {rudder: 1}
      - - coefficient: 0.030897474448707447
          powers: {rudder: 1}
      - - coefficient: 0.021513330099787134
          powers: {rudder: 1}
      - - coefficient: 0.01750164161144973
          powers: {rudder: 1}
      - - coefficient: -75.52545822802382
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 121.30167913845453
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 670.9999161466679
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 0.6526373331828657
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.037527111886415165
          powers: {alpha: 1, rudder: 1}
        - coefficient: -133.72261680376002
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.7503000610138688
          powers: {beta: 2, rudder: 1}
        - coefficient: -911.9604341454558
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: 17.820769326387182
          powers: {beta: 2, rudder: 1}
        - coefficient: 119.4757392634414
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 37.23727839911441
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -25.91047971993468
          powers: {beta: 4, rudder: 1}
        - coefficient: -180.397446638243
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -156.09863432641387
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
      blend: compact
      hold: rational
    - kind: blended
      name: CX_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.039221707389720695
          powers: {rudder: 1}
      - - coefficient: -0.043982040771949754
          powers: {rudder: 1}
      - - coefficient: -0.053794715795071
          powers: {rudder: 1}
      - - coefficient: -0.04193180667411221
          powers: {rudder: 1}
      - - coefficient: -0.030897474448707447
          powers: {rudder: 1}
      - - coefficient: -0.021513330099787134
          powers: {rudder: 1}
      - - coefficient: -0.01750164161144973
          powers: {rudder: 1}
      - - coefficient: 75.52545822802382
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -121.30167913845453
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -670.9999161466679
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.6526373331828657
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.037527111886415165
          powers: {alpha: 1, rudder: 1}
        - coefficient: 133.72261680376002
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 0.7503000610138688
          powers: {beta: 2, rudder: 1}
        - coefficient: 911.9604341454558
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: -17.820769326387182
          powers: {beta: 2, rudder: 1}
        - coefficient: -119.4757392634414
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -37.23727839911441
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 25.91047971993468
          powers: {beta: 4, rudder: 1}
        - coefficient: 180.397446638243
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 156.09863432641387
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
      blend: compact
      hold: rational
    - kind: blended
      name: CX_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 1.555292735595257
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 3.6723890811455115
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: 0.42016166853883663
          powers: {beta: 5, rudder: 1}
        - coefficient: 3.4315770183328302
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 11.246197592905185
          powers: {alpha: 2, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.04734330994374829
          powers: {rudder: 1}
      - - coefficient: -0.04751356776089095
          powers: {rudder: 1}
      - - coefficient: -0.05448078540365384
          powers: {rudder: 1}
      - - coefficient: -0.041441427124036964
          powers: {rudder: 1}
      - - coefficient: -0.028509025604843675
          powers: {rudder: 1}
      - - coefficient: -0.024712621251539703
          powers: {rudder: 1}
      - - coefficient: -0.025431237753991465
          powers: {rudder: 1}
      - - coefficient: 0.013041989178739812
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.008141749298916489
          powers: {rudder: 1}
      - - coefficient: 123.6530617259018
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 7.854999101356795
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -0.6545404953749864
          powers: {beta: 6, rudder: 1}
        - coefficient: -50.03616716383479
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 0.15345108173071736
          powers: {beta: 2, rudder: 1}
        - coefficient: -4.176776074993057
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 0.010052740996793303
          powers: {rudder: 1}
        - coefficient: 101.85096995313812
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 33.44317106102605
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 2.7266855185437646
          powers: {beta: 6, rudder: 1}
        - coefficient: -4.634991727411764
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 51.08280811795161
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.48237824797315554
          powers: {beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.04734330994374829
          powers: {rudder: 1}
      - - coefficient: 0.04751356776089095
          powers: {rudder: 1}
      - - coefficient: 0.05448078540365384
          powers: {rudder: 1}
      - - coefficient: 0.041441427124036964
          powers: {rudder: 1}
      - - coefficient: 0.028509025604843675
          powers: {rudder: 1}
      - - coefficient: 0.024712621251539703
          powers: {rudder: 1}
      - - coefficient: 0.025431237753991465
          powers: {rudder: 1}
      - - coefficient: -0.013041989178739812
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.008141749298916489
          powers: {rudder: 1}
      - - coefficient: -123.6530617259018
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: -7.854999101356795
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 0.6545404953749864
          powers: {beta: 6, rudder: 1}
        - coefficient: 50.03616716383479
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -0.15345108173071736
          powers: {beta: 2, rudder: 1}
        - coefficient: 4.176776074993057
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: -0.010052740996793303
          powers: {rudder: 1}
        - coefficient: -101.85096995313812
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -33.44317106102605
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -2.7266855185437646
          powers: {beta: 6, rudder: 1}
        - coefficient: 4.634991727411764
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -51.08280811795161
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 0.48237824797315554
          powers: {beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CX_q_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988, 0.6981317007977318, 0.9599310885968813, 1.2217304763960306, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 106.27268275230588
          powers: {q_hat: 2}
        - coefficient: -8191.619752897707
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -1.290300168343924
          powers: {q_hat: 1}
        - coefficient: 9.843914806420907
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 1885.973064886696
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 88295.2323131475
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 19.650540525649486
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 1241.7357511596917
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -2031.1571232379101
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 221.3242246286033
          powers: {q_hat: 2}
        - coefficient: -38366.09666239942
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 8223.242683665516
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: 3.9508581603475337
          powers: {q_hat: 1}
        - coefficient: 88.2041013592901
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -8675.480650328282
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -3347158.8209640505
          powers: {q_hat: 4}
        - coefficient: 13163.475251465494
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -946422.3209872631
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 8.062460535306847
          powers: {q_hat: 1}
        - coefficient: 64.32522646404907
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -9406975.944789419
          powers: {q_hat: 4}
        - coefficient: 13640984230.914549
          powers: {alpha: 2, q_hat: 4}
        - coefficient: -49702.5939472781
          powers: {q_hat: 3}
        - coefficient: 93415653.7738332
          powers: {alpha: 1, q_hat: 4}
      - - coefficient: 8.471251245768803
          powers: {q_hat: 1}
        - coefficient: 16675.13426738088
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 349.83925146706247
          powers: {q_hat: 2}
        - coefficient: -39594.70757003025
          powers: {q_hat: 3}
        - coefficient: -4857903.560418971
          powers: {q_hat: 4}
        - coefficient: 2408229813.0280237
          powers: {alpha: 3, q_hat: 3}
      - - coefficient: 7.1960501604368465
          powers: {q_hat: 1}
        - coefficient: 699.5013330546803
          powers: {q_hat: 2}
        - coefficient: 11074.220140728268
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -59.96730511213596
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -229780.54398024196
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 1494363.1934642817
          powers: {alpha: 1, q_hat: 3}
      - - coefficient: 6.078474704106244
          powers: {q_hat: 1}
        - coefficient: 851.9108558963495
          powers: {q_hat: 2}
        - coefficient: -71.58295922072189
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 1148143.9928228734
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -150259.08900115947
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -4658327059.343899
          powers: {alpha: 2, q_hat: 4}
      - - coefficient: 2.7408485670822076
          powers: {q_hat: 1}
        - coefficient: 446.6267935208274
          powers: {q_hat: 2}
        - coefficient: -37.95250724968436
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -6555.1864420045085
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 45172.58434472387
          powers: {q_hat: 3}
        - coefficient: 6122730.750604075
          powers: {q_hat: 4}
      - - coefficient: 0.7683574684625682
          powers: {q_hat: 1}
        - coefficient: 318.86576263893187
          powers: {q_hat: 2}
        - coefficient: -18.161326002860342
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -6676.696680830973
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 42599.35773849251
          powers: {q_hat: 3}
        - coefficient: -22697.301855591013
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: 101.3109165088551
          powers: {q_hat: 2}
        - coefficient: 12500.319794465066
          powers: {q_hat: 3}
        - coefficient: -130255.3442705526
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -724103.4616958555
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -337714.02598440624
          powers: {alpha: 2, q_hat: 3}
        - coefficient: 46663.45826776933
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: -21.95408701593162
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 33.44205241267749
          powers: {q_hat: 2}
        - coefficient: -1226.7210305892138
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -1067.847285530533
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -6283.943812142327
          powers: {alpha: 1, q_hat: 3}
      - - coefficient: 3492.7065326535485
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 0.4620479508508207
          powers: {q_hat: 1}
        - coefficient: 618.0193954660635
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -18584.1175333585
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -3.996367313370447
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 2.273701308422847
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: 122.8292121050965
          powers: {q_hat: 2}
        - coefficient: 0.05177480596357744
          powers: {q_hat: 1}
        - coefficient: 47.166174696900555
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 0.017030880221271565
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2471475.8007970056
          powers: {alpha: 3, q_hat: 3}
        - coefficient: -1233.4374437220229
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: 212.3560486464712
          powers: {q_hat: 2}
        - coefficient: -2304230.9413636066
          powers: {q_hat: 4}
      - - coefficient: 191.82170062287827
          powers: {q_hat: 2}
        - coefficient: -1853185.5392205084
          powers: {q_hat: 4}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
      blend: compact
      hold: rational
    CY:
    - kind: blended
      name: CY_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.9842901043469356
          powers: {beta: 1}
      - - coefficient: -1.009402372256304
          powers: {beta: 1}
      - - coefficient: -1.0132411455484982
          powers: {beta: 1}
      - - coefficient: -1.0012224232145885
          powers: {beta: 1}
        - coefficient: -0.38761853343038183
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.0398448645502127
          powers: {beta: 1}
        - coefficient: -0.3070758682590328
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.1165081115711923
          powers: {beta: 1}
        - coefficient: -0.3714158304722867
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.1412374727727606
          powers: {beta: 1}
        - coefficient: 3.011653644885756
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.17215483389367278
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.0200941186009411
          powers: {beta: 1}
        - coefficient: -0.15177690527395513
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.004972754653005279
          powers: {beta: 3}
        - coefficient: -61.53222657207377
          powers: {alpha: 3, beta: 1}
        - coefficient: -0.07347571795209207
          powers: {alpha: 1, beta: 5}
        - coefficient: 323.54046234917223
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.8522782986235187
          powers: {alpha: 1, beta: 1}
        - coefficient: -421.3848315113765
          powers: {alpha: 3, beta: 5}
        - coefficient: -43.757715603030015
          powers: {alpha: 2, beta: 5}
        - coefficient: -6.010392749825503
          powers: {alpha: 2, beta: 1}
        - coefficient: 31.824283749433537
          powers: {alpha: 2, beta: 3}
      - - coefficient: -1.2777284426976774
          powers: {beta: 1}
        - coefficient: 1.5570839567267292
          powers: {beta: 3}
        - coefficient: -26.906593213910817
          powers: {alpha: 1, beta: 5}
        - coefficient: -1.3294191788093954
          powers: {beta: 5}
        - coefficient: -4.395351395553066
          powers: {alpha: 1, beta: 1}
        - coefficient: 24.406973491241697
          powers: {alpha: 1, beta: 3}
        - coefficient: 31.365416057226124
          powers: {alpha: 2, beta: 3}
        - coefficient: -4.46880238310373
          powers: {alpha: 2, beta: 1}
        - coefficient: -29.992079239470876
          powers: {alpha: 2, beta: 5}
        - coefficient: 6.501576222186072
          powers: {alpha: 3, beta: 1}
        - coefficient: -3.6737496138444325
          powers: {alpha: 3, beta: 3}
      - - coefficient: -2.605321510208883
          powers: {beta: 1}
        - coefficient: 9.864067014513726
          powers: {beta: 3}
        - coefficient: -32.551935928989586
          powers: {alpha: 1, beta: 5}
        - coefficient: -10.495089018233807
          powers: {beta: 5}
        - coefficient: -0.893754614718186
          powers: {alpha: 2, beta: 1}
        - coefficient: 29.342056204543816
          powers: {alpha: 1, beta: 3}
        - coefficient: -4.329908999830153
          powers: {alpha: 1, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CY_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - []
      - []
      - - coefficient: 0.02859722136905981
          powers: {aileron: 1}
      - - coefficient: 0.032606878363895364
          powers: {aileron: 1}
      - []
      - []
      - []
      - []
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CY_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 3.45477450847666
          powers: {beta: 5, aileron: 1}
        - coefficient: -29.892942594591972
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 282.51743052873644
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -5.080628933779929
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 0.7120677280692834
          powers: {beta: 5, aileron: 1}
        - coefficient: 26.751431778345943
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 334.20998472982154
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 0.5710468834760033
          powers: {beta: 3, aileron: 1}
        - coefficient: 1710.2041837880006
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -12.622023720860113
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 2.4030459898768974
          powers: {beta: 3, aileron: 1}
        - coefficient: 4.259461853782307
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -27.122755362703572
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 12.373976984300118
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -172.8091410487353
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 634.9073005551206
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -3.867103249300093
          powers: {beta: 5, aileron: 1}
      - - coefficient: -79.79103231313861
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.31816629704672905
          powers: {beta: 1, aileron: 1}
        - coefficient: -98.73547011283445
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3346.6964000486155
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -5.767508937274529
          powers: {beta: 5, aileron: 1}
        - coefficient: 3.529133503647508
          powers: {beta: 3, aileron: 1}
      - - coefficient: -15.67099693797891
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1.3496204976373372
          powers: {beta: 1, aileron: 1}
        - coefficient: -560.2930301521873
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1.7949655684737178
          powers: {beta: 3, aileron: 1}
        - coefficient: -305.48570860487877
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 223.6881155808551
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -7.0614388986783885
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 2488.96683174543
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 429.7298245938362
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4551.937617166594
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -14.847980264428214
          powers: {beta: 3, aileron: 1}
        - coefficient: 691.2305883879376
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 28.85808928169468
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 21.452211693398738
          powers: {beta: 5, aileron: 1}
        - coefficient: -801.2645789236125
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -124.73018175072761
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 163.9585757636993
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 31.233919199436635
          powers: {beta: 1, aileron: 1}
        - coefficient: 268.2632119929917
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -88.58042117948376
          powers: {beta: 3, aileron: 1}
        - coefficient: -600.4074742756409
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -878.1191114200025
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1364.680592502663
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 430.91902717715374
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 90.81952964105474
          powers: {beta: 5, aileron: 1}
        - coefficient: 521.0393378644891
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 3250.05879126669
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 67.36452145398123
          powers: {beta: 1, aileron: 1}
        - coefficient: 480.19208740911574
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 4697.926898024022
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -6311.391416432713
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -85.69451106988404
          powers: {beta: 3, aileron: 1}
        - coefficient: -1201.983830215035
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 68.9756168609672
          powers: {beta: 5, aileron: 1}
        - coefficient: -250.93851543791098
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -109.71155770677802
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 16939.45080046171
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
      blend: compact
      hold: rational
    - kind: blended
      name: CY_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -3.45477450847666
          powers: {beta: 5, aileron: 1}
        - coefficient: 29.892942594591972
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -282.51743052873644
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 5.080628933779929
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -0.7120677280692834
          powers: {beta: 5, aileron: 1}
        - coefficient: -26.751431778345943
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -334.20998472982154
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -0.5710468834760033
          powers: {beta: 3, aileron: 1}
        - coefficient: -1710.2041837880006
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 12.622023720860113
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -2.4030459898768974
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.259461853782307
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 27.122755362703572
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -12.373976984300118
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 172.8091410487353
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -634.9073005551206
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 3.867103249300093
          powers: {beta: 5, aileron: 1}
      - - coefficient: 79.79103231313861
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.31816629704672905
          powers: {beta: 1, aileron: 1}
        - coefficient: 98.73547011283445
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3346.6964000486155
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 5.767508937274529
          powers: {beta: 5, aileron: 1}
        - coefficient: -3.529133503647508
          powers: {beta: 3, aileron: 1}
      - - coefficient: 15.67099693797891
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.3496204976373372
          powers: {beta: 1, aileron: 1}
        - coefficient: 560.2930301521873
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.7949655684737178
          powers: {beta: 3, aileron: 1}
        - coefficient: 305.48570860487877
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -223.6881155808551
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 7.0614388986783885
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -2488.96683174543
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -429.7298245938362
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4551.937617166594
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 14.847980264428214
          powers: {beta: 3, aileron: 1}
        - coefficient: -691.2305883879376
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -28.85808928169468
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -21.452211693398738
          powers: {beta: 5, aileron: 1}
        - coefficient: 801.2645789236125
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 124.73018175072761
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -163.9585757636993
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -31.233919199436635
          powers: {beta: 1, aileron: 1}
        - coefficient: -268.2632119929917
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 88.58042117948376
          powers: {beta: 3, aileron: 1}
        - coefficient: 600.4074742756409
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 878.1191114200025
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1364.680592502663
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -430.91902717715374
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -90.81952964105474
          powers: {beta: 5, aileron: 1}
        - coefficient: -521.0393378644891
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -3250.05879126669
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -67.36452145398123
          powers: {beta: 1, aileron: 1}
        - coefficient: -480.19208740911574
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -4697.926898024022
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 6311.391416432713
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 85.69451106988404
          powers: {beta: 3, aileron: 1}
        - coefficient: 1201.983830215035
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -68.9756168609672
          powers: {beta: 5, aileron: 1}
        - coefficient: 250.93851543791098
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 109.71155770677802
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -16939.45080046171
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
      blend: compact
      hold: rational
    - kind: blended
      name: CY_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.10903466763140479
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.025117480637665352
          powers: {aileron: 1}
      - - coefficient: -0.02647309054335723
          powers: {aileron: 1}
      - - coefficient: -0.04560084323847075
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.025042329518409387
          powers: {aileron: 1}
      - - coefficient: -0.03952440577136611
          powers: {aileron: 1}
      - - coefficient: -0.029540458702048335
          powers: {aileron: 1}
        - coefficient: 1.462390034485074
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.03533789282979464
          powers: {aileron: 1}
      - - coefficient: -0.028381571505948753
          powers: {aileron: 1}
        - coefficient: 0.18906094303330687
          powers: {alpha: 1, aileron: 1}
      - []
      - []
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CY_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -2503.0155977244176
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.512987239467659
          powers: {beta: 3, aileron: 1}
        - coefficient: 286.4188364400224
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 10.157248529988049
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.8816508596139062
          powers: {beta: 5, aileron: 1}
        - coefficient: 50.51383393992637
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 0.667899173800937
          powers: {beta: 5, aileron: 1}
        - coefficient: -13.18683325268561
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2034.4270547404965
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -16.18529904668966
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.0446733071980348
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.2950998320779422
          powers: {beta: 3, aileron: 1}
        - coefficient: -236.7604708619799
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 6.4827529548283325
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 1.2025095186319945
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.14360728229139844
          powers: {beta: 1, aileron: 1}
        - coefficient: -9.868623093989031
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 11.85117318808636
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -23.04579152528382
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 674.5918650440996
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -78.21348204951661
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.8802786768836806
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 165.9236939670956
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.08865194864718604
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.7210487451005596
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.1482730331096718
          powers: {beta: 3, aileron: 1}
      - - coefficient: 4.061961684386437
          powers: {beta: 3, aileron: 1}
        - coefficient: 4.724622635524396
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -11.767609801280027
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -5.106211982233738
          powers: {beta: 5, aileron: 1}
      - - coefficient: -937.1683644912271
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -116.6541094630229
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 6.169739764158548
          powers: {beta: 3, aileron: 1}
        - coefficient: -7.428585249132323
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.03212911614889872
          powers: {beta: 1, aileron: 1}
        - coefficient: 811.9437798797485
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 7.515471085612316
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -16.632659335139696
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -8.334178132895245
          powers: {beta: 1, aileron: 1}
        - coefficient: -79.49011114170783
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1668.9187472902863
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 183.96411287827937
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4106.197376041431
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 130.67704115486114
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -14.18860847065467
          powers: {beta: 5, aileron: 1}
        - coefficient: -1107.4976027441319
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1438.0483739261012
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 13.32699276018639
          powers: {beta: 3, aileron: 1}
      - - coefficient: -3.1235649365788025
          powers: {beta: 1, aileron: 1}
        - coefficient: 217.51806896625834
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -969.4620690513718
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -561.3248435565746
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -90.05250456548835
          powers: {beta: 3, aileron: 1}
        - coefficient: 178.9436265538309
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 97.85813329331366
          powers: {beta: 5, aileron: 1}
        - coefficient: 106.71762964172642
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 921.2288994420232
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2333.3821996663546
          powers: {alpha: 3, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CY_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 2503.0155977244176
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.512987239467659
          powers: {beta: 3, aileron: 1}
        - coefficient: -286.4188364400224
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -10.157248529988049
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.8816508596139062
          powers: {beta: 5, aileron: 1}
        - coefficient: -50.51383393992637
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -0.667899173800937
          powers: {beta: 5, aileron: 1}
        - coefficient: 13.18683325268561
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2034.4270547404965
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 16.18529904668966
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.0446733071980348
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.2950998320779422
          powers: {beta: 3, aileron: 1}
        - coefficient: 236.7604708619799
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -6.4827529548283325
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -1.2025095186319945
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.14360728229139844
          powers: {beta: 1, aileron: 1}
        - coefficient: 9.868623093989031
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -11.85117318808636
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 23.04579152528382
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -674.5918650440996
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 78.21348204951661
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.8802786768836806
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -165.9236939670956
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.08865194864718604
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.7210487451005596
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.1482730331096718
          powers: {beta: 3, aileron: 1}
      - - coefficient: -4.061961684386437
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.724622635524396
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 11.767609801280027
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 5.106211982233738
          powers: {beta: 5, aileron: 1}
      - - coefficient: 937.1683644912271
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 116.6541094630229
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -6.169739764158548
          powers: {beta: 3, aileron: 1}
        - coefficient: 7.428585249132323
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.03212911614889872
          powers: {beta: 1, aileron: 1}
        - coefficient: -811.9437798797485
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -7.515471085612316
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 16.632659335139696
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 8.334178132895245
          powers: {beta: 1, aileron: 1}
        - coefficient: 79.49011114170783
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1668.9187472902863
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -183.96411287827937
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4106.197376041431
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -130.67704115486114
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 14.18860847065467
          powers: {beta: 5, aileron: 1}
        - coefficient: 1107.4976027441319
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1438.0483739261012
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -13.32699276018639
          powers: {beta: 3, aileron: 1}
      - - coefficient: 3.1235649365788025
          powers: {beta: 1, aileron: 1}
        - coefficient: -217.51806896625834
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 969.4620690513718
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 561.3248435565746
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 90.05250456548835
          powers: {beta: 3, aileron: 1}
        - coefficient: -178.9436265538309
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -97.85813329331366
          powers: {beta: 5, aileron: 1}
        - coefficient: -106.71762964172642
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -921.2288994420232
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2333.3821996663546
          powers: {alpha: 3, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, -0.016622183352326948]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CY_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.09164994945183022
          powers: {rudder: 1}
      - - coefficient: 0.09426213682379042
          powers: {rudder: 1}
      - - coefficient: 0.10859061218825626
          powers: {rudder: 1}
      - - coefficient: 0.09313677372911085
          powers: {rudder: 1}
      - - coefficient: 0.09030628047615386
          powers: {rudder: 1}
      - []
      - []
      - []
      - - coefficient: 323.0012828935337
          powers: {alpha: 3, rudder: 1}
        - coefficient: 45.38787313228482
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.16494549687876062
          powers: {rudder: 1}
        - coefficient: -384.42360473484683
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -30.26410528623219
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 6.2477221970179855
          powers: {rudder: 1}
        - coefficient: 40.160026305447275
          powers: {alpha: 1, rudder: 1}
        - coefficient: -25.00175050790805
          powers: {alpha: 2, rudder: 1}
        - coefficient: -6.745764359127327
          powers: {beta: 2, rudder: 1}
        - coefficient: -46.75968506000284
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
      blend: compact
      hold: rational
    - kind: blended
      name: CY_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 0.7786460407637498
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.7596931603851454
          powers: {beta: 3, rudder: 1}
      - - coefficient: -167.33448555890104
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 1172.150121594994
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -1330.679151054281
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -2.5512866134102747
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 35.42098068684314
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -43.678785295420845
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 13041.408311583275
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 7.254061617126689
          powers: {beta: 1, rudder: 1}
        - coefficient: -159.23701322359406
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -30.823274888162608
          powers: {beta: 3, rudder: 1}
        - coefficient: 35.18814666304215
          powers: {beta: 5, rudder: 1}
        - coefficient: -16868.013522382294
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -2449.112004786071
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -92.34768546341968
          powers: {beta: 3, rudder: 1}
        - coefficient: -59.08853367167061
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 104.96272293034549
          powers: {beta: 5, rudder: 1}
        - coefficient: 591.1162693920862
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -3390.463732801215
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 4670.348338187671
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 6.242411220919818
          powers: {beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CY_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -0.7786460407637498
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.7596931603851454
          powers: {beta: 3, rudder: 1}
      - - coefficient: 167.33448555890104
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1172.150121594994
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 1330.679151054281
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 2.5512866134102747
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -35.42098068684314
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 43.678785295420845
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -13041.408311583275
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -7.254061617126689
          powers: {beta: 1, rudder: 1}
        - coefficient: 159.23701322359406
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 30.823274888162608
          powers: {beta: 3, rudder: 1}
        - coefficient: -35.18814666304215
          powers: {beta: 5, rudder: 1}
        - coefficient: 16868.013522382294
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 2449.112004786071
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 92.34768546341968
          powers: {beta: 3, rudder: 1}
        - coefficient: 59.08853367167061
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -104.96272293034549
          powers: {beta: 5, rudder: 1}
        - coefficient: -591.1162693920862
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 3390.463732801215
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -4670.348338187671
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -6.242411220919818
          powers: {beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: polynomial
      name: CY_rudder+-30sat
      terms:
      - coefficient: -3.257811641840611
        powers: {alpha: 7, rudder: 1}
      - coefficient: 9.731586993222589
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 7.6001657660456825
        powers: {alpha: 6, rudder: 1}
      - coefficient: -22.19631842007482
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 0.2027849452893629
        powers: {rudder: 1}
      - coefficient: -4.42633034159389
        powers: {alpha: 5, rudder: 1}
      - coefficient: 12.542683685830397
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -0.17913329696295338
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.0642223672477135
        powers: {alpha: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CY_rudder+-30pos
      terms:
      - coefficient: -151.59171206487767
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 24.967447964428008
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: -97.84017681910014
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: -27.825220146035036
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: 67.23161235888594
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -23.08076413424702
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -5.794521055298202
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: 0.20248688239639065
        powers: {beta: 1, rudder: 1}
      - coefficient: 17.070404735934392
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: -0.22873736814212514
        powers: {beta: 3, rudder: 1}
      - coefficient: 96.1811830639351
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 105.76434791706431
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: 35.08476057707143
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: -40.51945107094914
        powers: {alpha: 3, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CY_rudder+-30neg
      terms:
      - coefficient: 151.59171206487767
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: -24.967447964428008
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: 97.84017681910014
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 27.825220146035036
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -67.23161235888594
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: 23.08076413424702
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 5.794521055298202
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: -0.20248688239639065
        powers: {beta: 1, rudder: 1}
      - coefficient: -17.070404735934392
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: 0.22873736814212514
        powers: {beta: 3, rudder: 1}
      - coefficient: -96.1811830639351
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: -105.76434791706431
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -35.08476057707143
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 40.51945107094914
        powers: {alpha: 3, beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      hold: rational
    - kind: blended
      name: CY_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 23.238120826864627
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: 105.66723328926734
          powers: {alpha: 1, p_hat: 3}
      - - coefficient: -0.7848903880408743
          powers: {alpha: 1, p_hat: 1}
      - - coefficient: 6.642650807370877
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: -0.27705553327943827
          powers: {p_hat: 1}
        - coefficient: -1.0633038823337513
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: 3.002505740500359
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -4915.2158354838075
          powers: {alpha: 1, p_hat: 5}
        - coefficient: -48726.80453858253
          powers: {p_hat: 7}
      - - coefficient: 0.6261082465277772
          powers: {p_hat: 1}
        - coefficient: -56.80762361795903
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -4330.731816971354
          powers: {p_hat: 5}
        - coefficient: 5810.637634985726
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 191.97603001102615
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -0.9586806957368258
          powers: {p_hat: 2}
      - - coefficient: -11.257957277120646
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 5479263.0013973005
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 937.3361113269995
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -300.76584057529067
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -0.3127141715702826
          powers: {p_hat: 1}
        - coefficient: 35.62313135348092
          powers: {p_hat: 3}
      - - coefficient: 158.7787844164027
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 19364.375705547696
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -1.1139318063904602
          powers: {p_hat: 1}
        - coefficient: 91.03518396233926
          powers: {p_hat: 3}
        - coefficient: -2004168.610125949
          powers: {alpha: 2, p_hat: 5}
        - coefficient: 61927919.78333625
          powers: {alpha: 3, p_hat: 7}
      - - coefficient: -46239.46070706195
          powers: {p_hat: 5}
        - coefficient: -11619454.978740584
          powers: {alpha: 1, p_hat: 7}
        - coefficient: -11953.23569685889
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -42382.398061075
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 741.6072430153603
          powers: {p_hat: 3}
        - coefficient: -1.7034559635009425
          powers: {p_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CY_r_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.7263940078890093
          powers: {r_hat: 1}
        - coefficient: 132.59605320274227
          powers: {r_hat: 4}
      - - coefficient: 0.7969642701034735
          powers: {r_hat: 1}
        - coefficient: 141.28356194056153
          powers: {r_hat: 4}
      - - coefficient: 0.8980486205466255
          powers: {r_hat: 1}
      - - coefficient: 0.9584180603286209
          powers: {r_hat: 1}
        - coefficient: -216.18025239771308
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -15.504841379091117
          powers: {r_hat: 3}
      - - coefficient: -2.6262831430639153
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 0.9305790975241641
          powers: {r_hat: 1}
        - coefficient: -25.095616857627604
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 34.9415215221594
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -48.29436929838877
          powers: {r_hat: 3}
        - coefficient: 1341.801813364552
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: -9.335917355239863
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -0.7147339075252609
          powers: {r_hat: 1}
        - coefficient: 372.2978136671351
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 1179.6033272894786
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 34.68170014112656
          powers: {r_hat: 3}
        - coefficient: 55.86994262906728
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: -2.3772994518747694
          powers: {r_hat: 1}
        - coefficient: 152.44242983082094
          powers: {r_hat: 3}
        - coefficient: 24.34241812573035
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -6.819691059820076
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -2536.533127576942
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 526.3256574703479
          powers: {alpha: 1, r_hat: 3}
      - - coefficient: -0.8031254018005668
          powers: {r_hat: 1}
        - coefficient: 17.499319633173254
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -1446.5535887197748
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -190.12983868011426
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 613.8553933133257
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 13.337700063450535
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -8814.417952980537
          powers: {r_hat: 5}
        - coefficient: 101.16365807142442
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -15067.202160392997
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -7.578108048412407
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 0.5275189850890544
          powers: {r_hat: 1}
        - coefficient: 13231931.58851617
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: 817146.9103631537
          powers: {r_hat: 7}
        - coefficient: 0.651760005210145
          powers: {r_hat: 1}
        - coefficient: -18918.327655004927
          powers: {r_hat: 5}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      scale: 1.0
      blend: compact
      hold: rational
    CZ:
    - kind: blended
      name: CZ_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -175.43546674964352
          powers: {alpha: 3}
        - coefficient: 0.4108294349839703
          powers: {}
        - coefficient: -5.59026693997601
          powers: {alpha: 1}
        - coefficient: -1043.2835156994197
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.8423484599223179
          powers: {beta: 2}
        - coefficient: -8.409155079506117
          powers: {alpha: 1, beta: 4}
        - coefficient: 951.2263914811155
          powers: {alpha: 3, beta: 2}
        - coefficient: 1.1606311136336425
          powers: {beta: 4}
        - coefficient: 8.532999203647147
          powers: {alpha: 1, beta: 2}
        - coefficient: 30.547517568722864
          powers: {alpha: 2}
        - coefficient: -233.28590694735627
          powers: {alpha: 2, beta: 2}
        - coefficient: 338.4705486128691
          powers: {alpha: 2, beta: 4}
      - - coefficient: -4.970118391923529
          powers: {alpha: 1}
        - coefficient: -0.37668551242774184
          powers: {}
        - coefficient: 3.9998625209923513
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.03409906500439313
          powers: {beta: 6}
        - coefficient: 1.3783375651214633
          powers: {alpha: 2}
        - coefficient: 113.34513055552533
          powers: {alpha: 3}
        - coefficient: -0.767775328160548
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.664694700578811
          powers: {beta: 4}
        - coefficient: -773.4736354638377
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.8428666958007203
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.07554128055160898
          powers: {beta: 2}
        - coefficient: -2.389084610349279
          powers: {alpha: 2, beta: 2}
        - coefficient: 4.714144865680798
          powers: {alpha: 2, beta: 4}
        - coefficient: 1063.1450252052205
          powers: {alpha: 3, beta: 4}
      - - coefficient: -0.8974861071333184
          powers: {}
        - coefficient: -2.432014050330093
          powers: {alpha: 1}
        - coefficient: 0.6160542077318767
          powers: {beta: 2}
        - coefficient: 21.389129954056894
          powers: {alpha: 2}
        - coefficient: 2.051956132999813
          powers: {alpha: 1, beta: 2}
        - coefficient: -47.697364313341154
          powers: {alpha: 2, beta: 2}
        - coefficient: -3.2613007161628316
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.029868368972743482
          powers: {beta: 4}
        - coefficient: 63.06578980670689
          powers: {alpha: 2, beta: 4}
        - coefficient: 14.71240119858345
          powers: {alpha: 3}
        - coefficient: -50.76403248342135
          powers: {alpha: 3, beta: 2}
        - coefficient: 210.75135235613163
          powers: {alpha: 3, beta: 4}
        - coefficient: 0.08394880900073871
          powers: {alpha: 1, beta: 6}
        - coefficient: -17.975034183135264
          powers: {alpha: 2, beta: 6}
      - - coefficient: -1.0511219554748505
          powers: {}
        - coefficient: -1.1346758565266606
          powers: {alpha: 1}
        - coefficient: 0.6107275083381545
          powers: {beta: 2}
        - coefficient: 19.322084218504965
          powers: {alpha: 2, beta: 2}
        - coefficient: -29.91333851817881
          powers: {alpha: 3}
        - coefficient: 11.711577010240042
          powers: {alpha: 2, beta: 6}
        - coefficient: -5.480939466194084
          powers: {alpha: 2}
        - coefficient: 13.734967570378721
          powers: {alpha: 3, beta: 2}
        - coefficient: 57.59978187443374
          powers: {alpha: 3, beta: 4}
        - coefficient: -18.503691713197643
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.013795188518971175
          powers: {beta: 4}
        - coefficient: 0.2565833613693861
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.006749889183312868
          powers: {beta: 6}
        - coefficient: -196.11080902826598
          powers: {alpha: 3, beta: 6}
      - - coefficient: -1.230650618355802
          powers: {}
        - coefficient: 0.7340078390989072
          powers: {beta: 2}
        - coefficient: -1.573799378591196
          powers: {alpha: 1}
        - coefficient: 1.6361209782316206
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.5338308064425161
          powers: {alpha: 2, beta: 2}
        - coefficient: -39.474200965046585
          powers: {alpha: 3}
        - coefficient: 72.89110550662588
          powers: {alpha: 3, beta: 2}
        - coefficient: 3.2506062995319467
          powers: {alpha: 2}
        - coefficient: -0.018592767726822463
          powers: {beta: 4}
        - coefficient: 0.012736453599491005
          powers: {beta: 6}
        - coefficient: -0.13293274550252981
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.02849564196107087
          powers: {alpha: 1, beta: 6}
        - coefficient: 5.964138637667456
          powers: {alpha: 2, beta: 4}
        - coefficient: -43.39188694150763
          powers: {alpha: 3, beta: 4}
      - - coefficient: -1.428580634161837
          powers: {}
        - coefficient: 1.021298287211098
          powers: {beta: 2}
        - coefficient: -1.2224197350312391
          powers: {alpha: 1}
        - coefficient: 1.168253190756493
          powers: {alpha: 1, beta: 2}
        - coefficient: 4.858295165549439
          powers: {alpha: 2}
        - coefficient: -15.497329034921918
          powers: {alpha: 2, beta: 2}
        - coefficient: -49.234668275399834
          powers: {alpha: 3, beta: 2}
        - coefficient: 18.685163836406122
          powers: {alpha: 3}
        - coefficient: -0.02356139551663406
          powers: {beta: 4}
        - coefficient: 0.016026919375964822
          powers: {beta: 6}
        - coefficient: -0.010513237485229658
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.08334932641680248
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.0036377601202829783
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.5806233220034425
          powers: {alpha: 2, beta: 4}
      - - coefficient: -1.6199525384322837
          powers: {}
        - coefficient: 1.1445755681886596
          powers: {beta: 2}
        - coefficient: -0.9234922491825402
          powers: {alpha: 1}
        - coefficient: -3.719323608016863
          powers: {alpha: 2}
        - coefficient: 10.825678007979736
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.1838344288977667
          powers: {alpha: 1, beta: 2}
        - coefficient: 14.673643289898667
          powers: {alpha: 3}
        - coefficient: -50.17879240876512
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.027023801751573852
          powers: {beta: 4}
        - coefficient: 0.01816982432098132
          powers: {beta: 6}
        - coefficient: 0.350990027943064
          powers: {alpha: 2, beta: 4}
        - coefficient: -1.6271374323873786
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.09146248826804658
          powers: {alpha: 2, beta: 6}
        - coefficient: -1.1227116463936095
          powers: {alpha: 3, beta: 6}
      - - coefficient: -1.7835018606801498
          powers: {}
        - coefficient: 1.0998721302021737
          powers: {beta: 2}
        - coefficient: -0.6593535653472309
          powers: {alpha: 1}
        - coefficient: -0.43591024448330806
          powers: {alpha: 1, beta: 2}
        - coefficient: 3.056639681730909
          powers: {alpha: 2}
        - coefficient: -8.784934675793668
          powers: {alpha: 2, beta: 2}
        - coefficient: -15.636737696644575
          powers: {alpha: 3}
        - coefficient: 4.970223388277502
          powers: {alpha: 3, beta: 1}
        - coefficient: 39.294307762407286
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.7166628394209623
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.012215113875987582
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.026676053849983533
          powers: {beta: 4}
        - coefficient: -0.0005551690889842749
          powers: {beta: 1}
        - coefficient: 0.01875745185758679
          powers: {beta: 6}
      - - coefficient: -1.8644761350375016
          powers: {}
        - coefficient: 0.6695854204924505
          powers: {beta: 2}
        - coefficient: -0.5275668826530384
          powers: {alpha: 1}
        - coefficient: -1.3568781060495845
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.8322050145109672
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.009650453097374114
          powers: {beta: 1}
        - coefficient: 0.1781440359921807
          powers: {alpha: 1, beta: 1}
        - coefficient: -1.8000583631733194
          powers: {alpha: 3}
        - coefficient: 1.16415630906848
          powers: {alpha: 3, beta: 1}
        - coefficient: -0.48792948280178433
          powers: {alpha: 2, beta: 1}
        - coefficient: 3.0138162704589595
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.39842217151763326
          powers: {alpha: 2}
        - coefficient: -0.007116221059452638
          powers: {beta: 4}
        - coefficient: 0.001406417026949574
          powers: {alpha: 1, beta: 4}
      - - coefficient: -1.970389714533565
          powers: {}
        - coefficient: -2.317034766104317
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.18004670470911224
          powers: {alpha: 1}
        - coefficient: 0.03646702093235858
          powers: {beta: 1}
        - coefficient: 0.04812144527577512
          powers: {beta: 2}
        - coefficient: 0.94510935176865
          powers: {alpha: 2}
        - coefficient: -0.2746332217387358
          powers: {alpha: 2, beta: 1}
        - coefficient: 15.590642165831882
          powers: {alpha: 3, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_elevator-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.16859887147653535
          powers: {elevator: 1}
        - coefficient: -1.1454446542325845
          powers: {beta: 6, elevator: 1}
        - coefficient: 5.705385070976253
          powers: {alpha: 3, elevator: 1}
        - coefficient: -71.6597864646888
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 48.03034121537149
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -5.35359061811807
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 1.7535435538902757
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -13.371481766600525
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 48.985899555545316
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -94.93486683318304
          powers: {alpha: 2, beta: 3, elevator: 1}
      - - coefficient: -0.0986745351742136
          powers: {elevator: 1}
        - coefficient: 1.1808306197268115
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.7983079049892083
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.6083770297375496
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.90978028460284
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -33.224087366039235
          powers: {alpha: 3, elevator: 1}
        - coefficient: 73.38294751413216
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 0.5415349838335386
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.30829772767479746
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -196.9506338773149
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -0.010905687114120174
          powers: {elevator: 1}
        - coefficient: -0.21015986829071928
          powers: {beta: 3, elevator: 1}
        - coefficient: -4.980969441788086
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -19.897680693715927
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.18081797894014628
          powers: {alpha: 1, elevator: 1}
        - coefficient: 12.719178186362402
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -575.923523461825
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 4.791597786530751
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.2058969454153542
          powers: {beta: 2, elevator: 1}
        - coefficient: 18.064212945957305
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.05132542625505343
          powers: {elevator: 1}
        - coefficient: -0.052234688677100655
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.0889208822340457
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.4216872162589301
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.030526428651490398
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.7368905678741091
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 10.997280981739662
          powers: {alpha: 2, elevator: 1}
        - coefficient: -899.7195200490046
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -0.03941922450379575
          powers: {elevator: 1}
        - coefficient: -9.271003486373127
          powers: {alpha: 2, elevator: 1}
        - coefficient: 33.44588397543198
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 65.16766778718807
          powers: {alpha: 3, elevator: 1}
        - coefficient: -31.883614443205833
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.1196139923171511
          powers: {elevator: 1}
        - coefficient: -1.31826413650718
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.5041076239548938
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.7063038584155268
          powers: {beta: 4, elevator: 1}
        - coefficient: 5.734463719817535
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -7.844494342564094
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -7.1806425450130655
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.26926516335483963
          powers: {elevator: 1}
        - coefficient: -1.0048347895650818
          powers: {alpha: 1, elevator: 1}
        - coefficient: -10.263584790498507
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.8463412179641372
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.2315819989073398
          powers: {beta: 4, elevator: 1}
        - coefficient: -14.573411962036706
          powers: {alpha: 3, elevator: 1}
        - coefficient: 6.99958660873576
          powers: {alpha: 2, elevator: 1}
        - coefficient: 4.771795729014641
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -29.114952351324668
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.35700723968576414
          powers: {elevator: 1}
        - coefficient: -3.3786825351028553
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.17494853999717
          powers: {alpha: 2, elevator: 1}
        - coefficient: -247.62012976697972
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 38.5840896999935
          powers: {alpha: 3, elevator: 1}
        - coefficient: 9.974676170064656
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 0.10624121280103392
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.4081280889821866
          powers: {beta: 2, elevator: 1}
        - coefficient: -8.167836075359306
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -7.40145683083445
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 5.204571990317458
          powers: {alpha: 1, elevator: 1}
        - coefficient: -17.610398760966728
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.5282776880557829
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.746564858370073
          powers: {alpha: 2, elevator: 1}
        - coefficient: -17.695183905667783
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.17528661531878972
          powers: {elevator: 1}
        - coefficient: -8.306578014689437
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -6.111365484667577
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.07873552221598666
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.4637297923740109
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: 2.7255942516834786
          powers: {elevator: 1}
        - coefficient: -12.50673884859855
          powers: {beta: 4, elevator: 1}
        - coefficient: 10.467083381391237
          powers: {alpha: 1, elevator: 1}
        - coefficient: -27.262999667616167
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -52.716634243825716
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.17071528031870267
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.8164699704302225
          powers: {beta: 2, elevator: 1}
        - coefficient: -9.153606831991704
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 163.73157774938448
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.6859362040930395
          powers: {alpha: 2, beta: 1, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_elevator-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.22685861544641486
          powers: {elevator: 1}
        - coefficient: 1.1483833477709464
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.182811000882689
          powers: {beta: 3, elevator: 1}
        - coefficient: -187.76320241412753
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -2.1896780226076826
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.5892972874249534
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.289292470537028
          powers: {beta: 5, elevator: 1}
        - coefficient: 540.5467007388019
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -2.034343856721565
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.2601576675670269
          powers: {beta: 1, elevator: 1}
      - - coefficient: -0.2769133918804507
          powers: {elevator: 1}
        - coefficient: -1.779369152427183
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.7467586796509945
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.468570745239847
          powers: {beta: 5, elevator: 1}
        - coefficient: 69.57557957206267
          powers: {alpha: 3, elevator: 1}
        - coefficient: 321.51254419827643
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -0.5005691743700125
          powers: {beta: 3, elevator: 1}
        - coefficient: 4.693776297426262
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 57.19085946479744
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -2384.9197012568275
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -0.36367478497652916
          powers: {elevator: 1}
        - coefficient: 0.5386147622758597
          powers: {beta: 4, elevator: 1}
        - coefficient: 20.67459106929497
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.41287217680776483
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.10044210122081927
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -3.426190535741154
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 4.860832839050252
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -14.200234862475668
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -0.16857086852194447
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.30670667032047316
          powers: {elevator: 1}
        - coefficient: 1.2556044593164926
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.388298154645665
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.15067049807029917
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.15170624728283644
          powers: {beta: 5, elevator: 1}
        - coefficient: -3.871204235373575
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 140.7350852897758
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.2311591734434026
          powers: {elevator: 1}
        - coefficient: 0.7137899647699838
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.15497772267151597
          powers: {elevator: 1}
        - coefficient: 1.0217513921322519
          powers: {alpha: 1, elevator: 1}
        - coefficient: 270.87031190555535
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 7.995461509148349
          powers: {alpha: 2, elevator: 1}
        - coefficient: -130.74243690143106
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.237936854418713
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 1.9827510616889115
          powers: {alpha: 1, elevator: 1}
        - coefficient: 215.9200487803937
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 25.523100033100874
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -20.34898728097796
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1.5418299791279655
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.027728685773847322
          powers: {elevator: 1}
        - coefficient: -11.891058955743741
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.5972979118342238
          powers: {beta: 2, elevator: 1}
        - coefficient: -12.432278153431774
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 57.87499263409642
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: 6.613897062906729
          powers: {beta: 4, elevator: 1}
        - coefficient: 25.195806998010976
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -55.727350844983945
          powers: {alpha: 3, elevator: 1}
        - coefficient: -6.202696942136363
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.2501022287336185
          powers: {elevator: 1}
        - coefficient: 0.1201373389920935
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.303571713956942
          powers: {beta: 2, elevator: 1}
        - coefficient: -18.05686052419209
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 144.71088425901988
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -7.3686117768755075
          powers: {alpha: 2, beta: 1, elevator: 1}
      - - coefficient: -9.029642565439318
          powers: {alpha: 1, elevator: 1}
        - coefficient: -20.84899946991572
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.9430865370287194
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 37.91203796484012
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.5231972598103268
          powers: {elevator: 1}
        - coefficient: 80.7155608941061
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 10.526385192419289
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 13.343679757691604
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.1637881340922039
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.013627469293706
          powers: {beta: 2, elevator: 1}
      - - coefficient: -5.092012973040846
          powers: {elevator: 1}
        - coefficient: 43.734045010464015
          powers: {beta: 4, elevator: 1}
        - coefficient: -21.59083878857111
          powers: {alpha: 1, elevator: 1}
        - coefficient: 141.540534874803
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -27.53065711443049
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.3301744844734558
          powers: {beta: 1, elevator: 1}
        - coefficient: 124.23726204422027
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -21.0950662552733
          powers: {beta: 6, elevator: 1}
        - coefficient: -99.88400283727172
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.7094840015629766
          powers: {alpha: 2, beta: 1, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.3331992208352811, -0.015866629563584814]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: polynomial
      name: CZ_elevator-10
      terms:
      - coefficient: 45.858778850441624
        powers: {alpha: 4, elevator: 1}
      - coefficient: -9.55298891930933
        powers: {alpha: 7, elevator: 1}
      - coefficient: -14.358675742882548
        powers: {alpha: 3, elevator: 1}
      - coefficient: 245.82462174706174
        powers: {alpha: 6, beta: 4, elevator: 1}
      - coefficient: 0.2759130335274273
        powers: {alpha: 3, beta: 1, elevator: 1}
      - coefficient: -49.3797792071166
        powers: {alpha: 2, beta: 4, elevator: 1}
      - coefficient: 131.206261823181
        powers: {alpha: 3, beta: 4, elevator: 1}
      - coefficient: -0.09852483959961011
        powers: {elevator: 1}
      - coefficient: 53.96006471647206
        powers: {alpha: 7, beta: 2, elevator: 1}
      - coefficient: -201.7513090020457
        powers: {alpha: 6, beta: 2, elevator: 1}
      - coefficient: 1.527871674136468
        powers: {alpha: 2, elevator: 1}
      - coefficient: 0.16732400710686207
        powers: {beta: 1, elevator: 1}
      - coefficient: -0.348172308175389
        powers: {alpha: 1, beta: 1, elevator: 1}
      - coefficient: 0.3630673615639225
        powers: {beta: 6, elevator: 1}
      - coefficient: -0.029714706794044997
        powers: {alpha: 7, beta: 3, elevator: 1}
      - coefficient: 41.59523982376672
        powers: {alpha: 6, elevator: 1}
      - coefficient: -65.28372237621018
        powers: {alpha: 5, elevator: 1}
      - coefficient: -65.21779016648608
        powers: {alpha: 7, beta: 4, elevator: 1}
      - coefficient: -267.11424780639635
        powers: {alpha: 5, beta: 4, elevator: 1}
      - coefficient: -110.58743017824911
        powers: {alpha: 3, beta: 2, elevator: 1}
      - coefficient: 217.37717509513567
        powers: {alpha: 5, beta: 2, elevator: 1}
      - coefficient: 42.76832431093048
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
      hold: rational
    - kind: polynomial
      name: CZ_elevator+10
      terms:
      - coefficient: -23.946483230948505
        powers: {alpha: 2, beta: 2, elevator: 1}
      - coefficient: 2.802284300988566
        powers: {alpha: 7, elevator: 1}
      - coefficient: -2.7831406809194243
        powers: {alpha: 2, elevator: 1}
      - coefficient: -0.9274487490433845
        powers: {alpha: 6, beta: 3, elevator: 1}
      - coefficient: -0.384116464473208
        powers: {beta: 2, elevator: 1}
      - coefficient: -1.8722976913737104
        powers: {beta: 5, elevator: 1}
      - coefficient: -17.468636105721195
        powers: {alpha: 6, elevator: 1}
      - coefficient: -0.6375374835635748
        powers: {alpha: 1, elevator: 1}
      - coefficient: -15.06018556365441
        powers: {alpha: 7, beta: 2, elevator: 1}
      - coefficient: -3.133063991994114
        powers: {alpha: 3, beta: 3, elevator: 1}
      - coefficient: 41.24063113776636
        powers: {alpha: 5, elevator: 1}
      - coefficient: -0.20963456952341752
        powers: {beta: 1, elevator: 1}
      - coefficient: 1.4444931730144817
        powers: {alpha: 2, beta: 1, elevator: 1}
      - coefficient: 6.088302280651319
        powers: {alpha: 1, beta: 2, elevator: 1}
      - coefficient: 76.46569403622483
        powers: {alpha: 6, beta: 2, elevator: 1}
      - coefficient: 92.04065086550621
        powers: {alpha: 4, beta: 2, elevator: 1}
      - coefficient: 0.969253417029418
        powers: {beta: 3, elevator: 1}
      - coefficient: -0.8685828105649198
        powers: {alpha: 3, beta: 1, elevator: 1}
      - coefficient: -0.35971982859554946
        powers: {alpha: 1, beta: 1, elevator: 1}
      - coefficient: 24.443856683638455
        powers: {alpha: 2, beta: 4, elevator: 1}
      - coefficient: -0.16439970042774385
        powers: {alpha: 7, beta: 5, elevator: 1}
      - coefficient: -7.632639147380184
        powers: {alpha: 1, beta: 4, elevator: 1}
      - coefficient: 0.6147029669575672
        powers: {beta: 4, elevator: 1}
      - coefficient: -15.473701271462787
        powers: {alpha: 3, beta: 4, elevator: 1}
      - coefficient: 2.750068443819167
        powers: {alpha: 5, beta: 3, elevator: 1}
      - coefficient: 0.03520205719115637
        powers: {elevator: 1}
      - coefficient: 22.75182673399532
        powers: {alpha: 3, elevator: 1}
      - coefficient: -45.84360607545898
        powers: {alpha: 4, elevator: 1}
      - coefficient: -135.41280284933185
        powers: {alpha: 5, beta: 2, elevator: 1}
      - coefficient: 2.453778767970586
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
      hold: rational
    - kind: polynomial
      name: CZ_elevator+20
      terms:
      - coefficient: -0.4788339342954199
        powers: {elevator: 1}
      - coefficient: 0.46748192356840673
        powers: {alpha: 1, elevator: 1}
      - coefficient: 0.09388808113961165
        powers: {alpha: 7, elevator: 1}
      - coefficient: 0.42870505837021244
        powers: {beta: 2, elevator: 1}
      - coefficient: -0.3703397456283264
        powers: {alpha: 3, beta: 2, elevator: 1}
      - coefficient: -9.944618630148218
        powers: {alpha: 7, beta: 6, elevator: 1}
      - coefficient: -12.287117684376053
        powers: {alpha: 4, beta: 6, elevator: 1}
      - coefficient: 20.6035303560439
        powers: {alpha: 6, beta: 6, elevator: 1}
      - coefficient: -0.12466432335743902
        powers: {alpha: 6, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      hold: rational
    - kind: blended
      name: CZ_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - []
      - - coefficient: 0.16224125868175598
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.07305716493983001
          powers: {beta: 1, aileron: 1}
      - - coefficient: 0.013799372813699445
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.08703228980532705
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 2.568936590211383
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 0.030293496422740058
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.3213559254241989
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 79.81988385904617
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -46.63267155122015
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.7073507043201495
          powers: {beta: 1, aileron: 1}
        - coefficient: -6.992832749515027
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.0862957610560422
          powers: {beta: 3, aileron: 1}
        - coefficient: 11.523411729717578
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -10.671177720821344
          powers: {beta: 5, aileron: 1}
        - coefficient: -2.9799151640028723
          powers: {beta: 1, aileron: 1}
        - coefficient: 10.681674416074545
          powers: {beta: 3, aileron: 1}
        - coefficient: 58.43960880959584
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -141.14601757285905
          powers: {alpha: 2, beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.23778249037518823
          powers: {aileron: 1}
        - coefficient: 1.5546449730237506
          powers: {beta: 2, aileron: 1}
        - coefficient: -7.566524781162634
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.6297058924324942
          powers: {beta: 4, aileron: 1}
        - coefficient: -98.77528379231434
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.6551109439238736
          powers: {alpha: 1, aileron: 1}
        - coefficient: 102.56266056177022
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.1732203961578197
          powers: {aileron: 1}
        - coefficient: -10.740203867505656
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.2662226313625669
          powers: {beta: 2, aileron: 1}
        - coefficient: 14.84367390688364
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1238.7464077060295
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -2.873525101582175
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.17994789705935077
          powers: {aileron: 1}
        - coefficient: -9.667644462412918
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1.1293812384795043
          powers: {beta: 2, aileron: 1}
        - coefficient: 270.07061495859807
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 814.7842030596037
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.7261595600922012
          powers: {alpha: 1, aileron: 1}
        - coefficient: 97.53217985611619
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.3044594065545205
          powers: {beta: 4, aileron: 1}
        - coefficient: -370.6059234475307
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.14554925024490437
          powers: {aileron: 1}
        - coefficient: 23.476685797009086
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1946.768821896472
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.21434657322314057
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.3324981865954759
          powers: {beta: 2, aileron: 1}
        - coefficient: 56.2515541021708
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 409.8770606727741
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -24.394372084401482
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.08902035942696286
          powers: {aileron: 1}
        - coefficient: -45.682611377387985
          powers: {alpha: 3, aileron: 1}
        - coefficient: -66.59415651476476
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.7845194610128631
          powers: {beta: 2, aileron: 1}
        - coefficient: -17.91962675389738
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.993659714809931
          powers: {beta: 4, aileron: 1}
      - - coefficient: 193.72039725689854
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.027676468079899014
          powers: {aileron: 1}
        - coefficient: -3.3218773223695397
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 85.94629866769301
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.34024936628391067
          powers: {beta: 4, aileron: 1}
        - coefficient: 2.784531578030614
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 37.12341759091889
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 4.385833684843671
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.05893096063784811
          powers: {aileron: 1}
        - coefficient: -4.191600478840964
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.4788015096478513
          powers: {alpha: 2, aileron: 1}
        - coefficient: -240.3967995387072
          powers: {alpha: 3, aileron: 1}
        - coefficient: 709.9297930407686
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -93.3573041914374
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.22775453451623803
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.3123005565784843
          powers: {aileron: 1}
        - coefficient: -108.0605802036987
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -3.8431599660090283
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1650.0498752930682
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 2081.1190596034785
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.2247857003482217
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.501253736841151
          powers: {alpha: 1, aileron: 1}
        - coefficient: -18.722111473571356
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: -14.520726794301757
          powers: {beta: 4, aileron: 1}
        - coefficient: -51.560609831321955
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.7129477275325069
          powers: {alpha: 1, aileron: 1}
        - coefficient: -261.1201540785658
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.08712058034228183
          powers: {aileron: 1}
        - coefficient: 4.421129790011391
          powers: {beta: 2, aileron: 1}
      - - coefficient: -843.1049566140283
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -19.941906147431315
          powers: {beta: 4, aileron: 1}
        - coefficient: 4.886638404442063
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.28592033420048873
          powers: {aileron: 1}
        - coefficient: -0.5884173201968531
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
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.23778249037518823
          powers: {aileron: 1}
        - coefficient: -1.5546449730237506
          powers: {beta: 2, aileron: 1}
        - coefficient: 7.566524781162634
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.6297058924324942
          powers: {beta: 4, aileron: 1}
        - coefficient: 98.77528379231434
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.6551109439238736
          powers: {alpha: 1, aileron: 1}
        - coefficient: -102.56266056177022
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.1732203961578197
          powers: {aileron: 1}
        - coefficient: 10.740203867505656
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.2662226313625669
          powers: {beta: 2, aileron: 1}
        - coefficient: -14.84367390688364
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1238.7464077060295
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 2.873525101582175
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.17994789705935077
          powers: {aileron: 1}
        - coefficient: 9.667644462412918
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1.1293812384795043
          powers: {beta: 2, aileron: 1}
        - coefficient: -270.07061495859807
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -814.7842030596037
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.7261595600922012
          powers: {alpha: 1, aileron: 1}
        - coefficient: -97.53217985611619
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.3044594065545205
          powers: {beta: 4, aileron: 1}
        - coefficient: 370.6059234475307
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.14554925024490437
          powers: {aileron: 1}
        - coefficient: -23.476685797009086
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1946.768821896472
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.21434657322314057
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.3324981865954759
          powers: {beta: 2, aileron: 1}
        - coefficient: -56.2515541021708
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -409.8770606727741
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 24.394372084401482
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.08902035942696286
          powers: {aileron: 1}
        - coefficient: 45.682611377387985
          powers: {alpha: 3, aileron: 1}
        - coefficient: 66.59415651476476
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.7845194610128631
          powers: {beta: 2, aileron: 1}
        - coefficient: 17.91962675389738
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.993659714809931
          powers: {beta: 4, aileron: 1}
      - - coefficient: -193.72039725689854
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.027676468079899014
          powers: {aileron: 1}
        - coefficient: 3.3218773223695397
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -85.94629866769301
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.34024936628391067
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.784531578030614
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -37.12341759091889
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -4.385833684843671
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.05893096063784811
          powers: {aileron: 1}
        - coefficient: 4.191600478840964
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.4788015096478513
          powers: {alpha: 2, aileron: 1}
        - coefficient: 240.3967995387072
          powers: {alpha: 3, aileron: 1}
        - coefficient: -709.9297930407686
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 93.3573041914374
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.22775453451623803
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.3123005565784843
          powers: {aileron: 1}
        - coefficient: 108.0605802036987
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 3.8431599660090283
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1650.0498752930682
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -2081.1190596034785
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.2247857003482217
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.501253736841151
          powers: {alpha: 1, aileron: 1}
        - coefficient: 18.722111473571356
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: 14.520726794301757
          powers: {beta: 4, aileron: 1}
        - coefficient: 51.560609831321955
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.7129477275325069
          powers: {alpha: 1, aileron: 1}
        - coefficient: 261.1201540785658
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.08712058034228183
          powers: {aileron: 1}
        - coefficient: -4.421129790011391
          powers: {beta: 2, aileron: 1}
      - - coefficient: 843.1049566140283
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 19.941906147431315
          powers: {beta: 4, aileron: 1}
        - coefficient: -4.886638404442063
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.28592033420048873
          powers: {aileron: 1}
        - coefficient: 0.5884173201968531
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
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.13922018642692788
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.09683568741219886
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.039736632605979566
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.211513760781662
          powers: {alpha: 1, beta: 1, aileron: 1}
      - []
      - []
      - - coefficient: -0.058847749560168736
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.11858867733686078
          powers: {beta: 3, aileron: 1}
      - - coefficient: 21.056817613190784
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -1.2030268080540472
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2.0539120732374796
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.30421317090075656
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.4200190782696305
          powers: {beta: 3, aileron: 1}
      - - coefficient: 8.63900734213748
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.7361420851276477
          powers: {beta: 1, aileron: 1}
        - coefficient: -7.69761188815353
          powers: {beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.13372905452637987
          powers: {aileron: 1}
        - coefficient: -0.7559451115589713
          powers: {beta: 2, aileron: 1}
        - coefficient: 12.613119018107609
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -113.80166334030936
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.05536373710043719
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.06166873369330374
          powers: {aileron: 1}
        - coefficient: 1253.2498263875352
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.1105331606097211
          powers: {beta: 2, aileron: 1}
        - coefficient: 80.05931756790172
          powers: {alpha: 3, aileron: 1}
        - coefficient: -3275.9443739203484
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 0.05250532259178503
          powers: {aileron: 1}
        - coefficient: -40.12971027069092
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.15425360635783306
          powers: {beta: 2, aileron: 1}
      - - coefficient: -8.932740100250175
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2690.731526681316
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.03561835027970497
          powers: {aileron: 1}
        - coefficient: -0.17722706169839852
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.354807962257456
          powers: {beta: 2, aileron: 1}
        - coefficient: -6.178445103448154
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 1.5020288213588655
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.829561983014494
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.07510857169002354
          powers: {aileron: 1}
        - coefficient: -0.3148775994501015
          powers: {beta: 2, aileron: 1}
        - coefficient: -195.1330134890546
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.37355541189202696
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.16407914304401
          powers: {aileron: 1}
        - coefficient: 1.0833060733158992
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.746665320678579
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.7719775062059522
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -329.41832647828545
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -2.1056642994811514
          powers: {alpha: 1, aileron: 1}
        - coefficient: 103.4282688800944
          powers: {alpha: 3, aileron: 1}
        - coefficient: -6.677822287260657
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.5959272636430739
          powers: {alpha: 1, aileron: 1}
        - coefficient: -146.46988146082572
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.5859466219731402
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.048191879523592523
          powers: {aileron: 1}
        - coefficient: 450.4276252639404
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 6.086761801910649
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1495.651086665396
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.4843844028214477
          powers: {alpha: 2, aileron: 1}
        - coefficient: 80.35070641830808
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 69.96757419210623
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -367.3813478475004
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 112.72486316363279
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -4.817703906463219
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.12365265407219869
          powers: {aileron: 1}
        - coefficient: 14.003211127908488
          powers: {beta: 4, aileron: 1}
      - - coefficient: -298.4108896367843
          powers: {alpha: 3, aileron: 1}
        - coefficient: -6.521462328602021
          powers: {alpha: 1, aileron: 1}
        - coefficient: -8.46113495806438
          powers: {beta: 2, aileron: 1}
        - coefficient: -317.0583063907874
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -72.73186386134103
          powers: {alpha: 2, aileron: 1}
        - coefficient: 22.393615712433444
          powers: {beta: 4, aileron: 1}
        - coefficient: -22.349298975658456
          powers: {alpha: 1, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.13372905452637987
          powers: {aileron: 1}
        - coefficient: 0.7559451115589713
          powers: {beta: 2, aileron: 1}
        - coefficient: -12.613119018107609
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 113.80166334030936
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.05536373710043719
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.06166873369330374
          powers: {aileron: 1}
        - coefficient: -1253.2498263875352
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.1105331606097211
          powers: {beta: 2, aileron: 1}
        - coefficient: -80.05931756790172
          powers: {alpha: 3, aileron: 1}
        - coefficient: 3275.9443739203484
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -0.05250532259178503
          powers: {aileron: 1}
        - coefficient: 40.12971027069092
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.15425360635783306
          powers: {beta: 2, aileron: 1}
      - - coefficient: 8.932740100250175
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2690.731526681316
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.03561835027970497
          powers: {aileron: 1}
        - coefficient: 0.17722706169839852
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.354807962257456
          powers: {beta: 2, aileron: 1}
        - coefficient: 6.178445103448154
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -1.5020288213588655
          powers: {alpha: 1, aileron: 1}
        - coefficient: 2.829561983014494
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.07510857169002354
          powers: {aileron: 1}
        - coefficient: 0.3148775994501015
          powers: {beta: 2, aileron: 1}
        - coefficient: 195.1330134890546
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.37355541189202696
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.16407914304401
          powers: {aileron: 1}
        - coefficient: -1.0833060733158992
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.746665320678579
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.7719775062059522
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 329.41832647828545
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 2.1056642994811514
          powers: {alpha: 1, aileron: 1}
        - coefficient: -103.4282688800944
          powers: {alpha: 3, aileron: 1}
        - coefficient: 6.677822287260657
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.5959272636430739
          powers: {alpha: 1, aileron: 1}
        - coefficient: 146.46988146082572
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.5859466219731402
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.048191879523592523
          powers: {aileron: 1}
        - coefficient: -450.4276252639404
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -6.086761801910649
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1495.651086665396
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.4843844028214477
          powers: {alpha: 2, aileron: 1}
        - coefficient: -80.35070641830808
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -69.96757419210623
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 367.3813478475004
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -112.72486316363279
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 4.817703906463219
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.12365265407219869
          powers: {aileron: 1}
        - coefficient: -14.003211127908488
          powers: {beta: 4, aileron: 1}
      - - coefficient: 298.4108896367843
          powers: {alpha: 3, aileron: 1}
        - coefficient: 6.521462328602021
          powers: {alpha: 1, aileron: 1}
        - coefficient: 8.46113495806438
          powers: {beta: 2, aileron: 1}
        - coefficient: 317.0583063907874
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 72.73186386134103
          powers: {alpha: 2, aileron: 1}
        - coefficient: -22.393615712433444
          powers: {beta: 4, aileron: 1}
        - coefficient: 22.349298975658456
          powers: {alpha: 1, beta: 2, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, -0.016622183352326948]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: polynomial
      name: CZ_rudder+-10sat
      terms:
      - coefficient: -31.961140048367305
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -40.749374413463975
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 46.39479678851897
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 55.70847571605554
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -30.988199720751027
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: 6.119977677847006
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 9.832589422743382
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 95.64661108738916
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -68.08520737242334
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: 4.738934168530275
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: -131.35350913401854
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 87.8451082947109
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -3.231576579559318
        powers: {alpha: 1, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CZ_rudder+-10pos
      terms:
      - coefficient: -5.883477468632992
        powers: {alpha: 7, rudder: 1}
      - coefficient: 297.67125245291044
        powers: {alpha: 5, beta: 6, rudder: 1}
      - coefficient: -0.4182988278880901
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -0.30653984370878706
        powers: {alpha: 1, rudder: 1}
      - coefficient: 34.795599196510466
        powers: {alpha: 6, rudder: 1}
      - coefficient: -35.93091519541184
        powers: {alpha: 3, rudder: 1}
      - coefficient: -45.754152786969826
        powers: {alpha: 2, beta: 6, rudder: 1}
      - coefficient: 208.18607925395008
        powers: {alpha: 3, beta: 6, rudder: 1}
      - coefficient: -83.98034415151265
        powers: {alpha: 6, beta: 6, rudder: 1}
      - coefficient: 1.0784920943702547
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: -0.14396329357397838
        powers: {beta: 2, rudder: 1}
      - coefficient: 0.6715467524180616
        powers: {beta: 6, rudder: 1}
      - coefficient: -377.6650407204207
        powers: {alpha: 4, beta: 6, rudder: 1}
      - coefficient: 74.44510166923912
        powers: {alpha: 4, rudder: 1}
      - coefficient: 7.689672300344956
        powers: {alpha: 2, rudder: 1}
      - coefficient: -74.53693285138833
        powers: {alpha: 5, rudder: 1}
      - coefficient: -0.037596108523296735
        powers: {rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CZ_rudder+-10neg
      terms:
      - coefficient: 5.883477468632992
        powers: {alpha: 7, rudder: 1}
      - coefficient: -297.67125245291044
        powers: {alpha: 5, beta: 6, rudder: 1}
      - coefficient: 0.4182988278880901
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 0.30653984370878706
        powers: {alpha: 1, rudder: 1}
      - coefficient: -34.795599196510466
        powers: {alpha: 6, rudder: 1}
      - coefficient: 35.93091519541184
        powers: {alpha: 3, rudder: 1}
      - coefficient: 45.754152786969826
        powers: {alpha: 2, beta: 6, rudder: 1}
      - coefficient: -208.18607925395008
        powers: {alpha: 3, beta: 6, rudder: 1}
      - coefficient: 83.98034415151265
        powers: {alpha: 6, beta: 6, rudder: 1}
      - coefficient: -1.0784920943702547
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.14396329357397838
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.6715467524180616
        powers: {beta: 6, rudder: 1}
      - coefficient: 377.6650407204207
        powers: {alpha: 4, beta: 6, rudder: 1}
      - coefficient: -74.44510166923912
        powers: {alpha: 4, rudder: 1}
      - coefficient: -7.689672300344956
        powers: {alpha: 2, rudder: 1}
      - coefficient: 74.53693285138833
        powers: {alpha: 5, rudder: 1}
      - coefficient: 0.037596108523296735
        powers: {rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
      hold: rational
    - kind: blended
      name: CZ_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - - coefficient: -0.10621917287571668
          powers: {beta: 3, rudder: 1}
      - []
      - []
      - - coefficient: 0.037686603572233156
          powers: {beta: 1, rudder: 1}
      - []
      - []
      - []
      - - coefficient: 18.99914020908216
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 156.29451531021135
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 25.2847326658872
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -137.8094780341357
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 2.176771838319552
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -14.470630427341609
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 7.064635438835007
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.735222514292115
          powers: {beta: 1, rudder: 1}
        - coefficient: -7.550391653038705
          powers: {beta: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.11964278888976412
          powers: {alpha: 1, rudder: 1}
      - []
      - - coefficient: -0.029943427613702233
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.01901045718725636
          powers: {rudder: 1}
      - []
      - - coefficient: 1.6078335126102112
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.01675502406222653
          powers: {rudder: 1}
      - - coefficient: -0.027752410871904366
          powers: {rudder: 1}
      - []
      - - coefficient: -1.108487713858391
          powers: {beta: 6, rudder: 1}
        - coefficient: 0.1195060045765631
          powers: {alpha: 1, beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.11964278888976412
          powers: {alpha: 1, rudder: 1}
      - []
      - - coefficient: 0.029943427613702233
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.01901045718725636
          powers: {rudder: 1}
      - []
      - - coefficient: -1.6078335126102112
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.01675502406222653
          powers: {rudder: 1}
      - - coefficient: 0.027752410871904366
          powers: {rudder: 1}
      - []
      - - coefficient: 1.108487713858391
          powers: {beta: 6, rudder: 1}
        - coefficient: -0.1195060045765631
          powers: {alpha: 1, beta: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: CZ_q_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -24.904966372671353
          powers: {q_hat: 1}
        - coefficient: 23198813.20642835
          powers: {q_hat: 4}
        - coefficient: -12095.230073873872
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 2282.618341057417
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 4201.773789038291
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: -25.989735002634816
          powers: {q_hat: 1}
        - coefficient: -143.68034819411176
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 33586935.45283414
          powers: {q_hat: 4}
        - coefficient: -2282.333688155967
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -59267750858244.84
          powers: {alpha: 2, q_hat: 6}
        - coefficient: -109919539.78400572
          powers: {alpha: 1, q_hat: 4}
      - - coefficient: -48.92508605743464
          powers: {q_hat: 1}
        - coefficient: -52.422439952028846
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2526.4558381698826
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -9895.682115153983
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 226.86605108312594
          powers: {q_hat: 2}
        - coefficient: 1977631983.6597893
          powers: {alpha: 2, q_hat: 4}
      - - coefficient: -45.698984444998175
          powers: {q_hat: 1}
        - coefficient: 99.30827227395592
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -346.57608512285555
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 11095.878868442018
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -34.95063471483833
          powers: {q_hat: 1}
        - coefficient: 90.08639208034357
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 21963.481208193894
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 3154.0008233499198
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -534.2831434157299
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 75.88986307989026
          powers: {q_hat: 2}
      - - coefficient: -32.78471862125927
          powers: {q_hat: 1}
        - coefficient: 1907.548536187294
          powers: {q_hat: 2}
        - coefficient: 5389.705928124607
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -27381.529116763
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 63.346395343745876
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -35.15334274451998
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -38.155765273651674
          powers: {q_hat: 1}
        - coefficient: 1529.3951216126325
          powers: {q_hat: 2}
        - coefficient: -14.604834246838777
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -833.7124036114931
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 55.52654011454419
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -39.853084022197926
          powers: {q_hat: 1}
        - coefficient: 1137.2294825367696
          powers: {q_hat: 2}
        - coefficient: 156.87218140750758
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: -39.836841563927926
          powers: {q_hat: 1}
        - coefficient: 1144.4270984604768
          powers: {q_hat: 2}
      - - coefficient: -39.83878797620563
          powers: {q_hat: 1}
        - coefficient: 1145.8612741430363
          powers: {q_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
      blend: compact
      hold: rational
    Cl:
    - kind: blended
      name: Cl_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.1023357416978873
          powers: {beta: 1}
        - coefficient: 0.15403295314130797
          powers: {beta: 3}
        - coefficient: -0.2507089510090691
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.1423766042567834
          powers: {beta: 1}
        - coefficient: 0.16089645158508267
          powers: {beta: 3}
        - coefficient: 0.04895811943086363
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.804763933828359
          powers: {alpha: 2, beta: 1}
        - coefficient: -4.555928585534324
          powers: {alpha: 2, beta: 5}
        - coefficient: 1.5980812362469219
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.1834810757079108
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.056440983078093185
          powers: {alpha: 1, beta: 5}
        - coefficient: 9.64701257605354
          powers: {alpha: 3, beta: 1}
        - coefficient: -30.47391285650594
          powers: {alpha: 3, beta: 5}
      - - coefficient: -0.14672658813653244
          powers: {beta: 1}
        - coefficient: 0.3225105224182226
          powers: {beta: 3}
        - coefficient: 0.7746773276820799
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.1894992467126032
          powers: {alpha: 1, beta: 3}
        - coefficient: 11.655034078808395
          powers: {alpha: 2, beta: 1}
        - coefficient: 71.1578984549878
          powers: {alpha: 2, beta: 5}
        - coefficient: -0.3598352295243777
          powers: {beta: 5}
        - coefficient: -59.12680231869191
          powers: {alpha: 2, beta: 3}
        - coefficient: -10.521635046789862
          powers: {alpha: 3, beta: 1}
        - coefficient: -237.83176540112626
          powers: {alpha: 3, beta: 3}
        - coefficient: -3.5090572727074214
          powers: {alpha: 1, beta: 5}
        - coefficient: 526.1625882767632
          powers: {alpha: 3, beta: 5}
        - coefficient: -1.6037068716177027e-14
          powers: {alpha: 2, beta: 4}
        - coefficient: 1.036057273709343e-17
          powers: {beta: 2}
      - - coefficient: -0.013163815073521398
          powers: {beta: 3}
        - coefficient: -0.030580104459081252
          powers: {beta: 1}
        - coefficient: -8.124345855297713
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.3870492341397044
          powers: {alpha: 1, beta: 1}
        - coefficient: -1.3066228900960515
          powers: {alpha: 1, beta: 3}
        - coefficient: 30.817988502358098
          powers: {alpha: 2, beta: 3}
        - coefficient: 1.0847646462111147
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.1713251654930374
          powers: {beta: 5}
        - coefficient: -28.264395237086344
          powers: {alpha: 2, beta: 5}
        - coefficient: 88.04839593041434
          powers: {alpha: 3, beta: 3}
        - coefficient: -50.29993677250429
          powers: {alpha: 3, beta: 1}
      - - coefficient: -0.2759458106253088
          powers: {beta: 3}
        - coefficient: 186.81618605543753
          powers: {alpha: 3, beta: 5}
        - coefficient: 3.644943363075866
          powers: {alpha: 2, beta: 1}
        - coefficient: 29.727395273992528
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.12692865477935708
          powers: {beta: 5}
        - coefficient: -84.83938288038725
          powers: {alpha: 3, beta: 3}
        - coefficient: -2.0959926994547358
          powers: {alpha: 1, beta: 3}
        - coefficient: 3.27414822179669
          powers: {alpha: 1, beta: 5}
        - coefficient: -23.591526058743153
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.008509683780811897
          powers: {beta: 1}
      - - coefficient: -0.04731389113044609
          powers: {beta: 1}
        - coefficient: -0.6304202340076595
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.3168516778080105
          powers: {beta: 3}
        - coefficient: 0.9127999003187472
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.29670999945891396
          powers: {beta: 5}
        - coefficient: -1.799603965277874
          powers: {alpha: 2, beta: 1}
        - coefficient: 27.014724972758405
          powers: {alpha: 3, beta: 1}
        - coefficient: 146.15970794893397
          powers: {alpha: 3, beta: 5}
        - coefficient: 16.361603735850753
          powers: {alpha: 2, beta: 3}
        - coefficient: -22.86050771126268
          powers: {alpha: 2, beta: 5}
        - coefficient: -118.63876337469193
          powers: {alpha: 3, beta: 3}
      - - coefficient: -0.13199616009604861
          powers: {beta: 1}
        - coefficient: -0.3013346235944917
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.07368791378509326
          powers: {beta: 3}
        - coefficient: 1.134356174792346
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.7829660265665109
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.8345198518945989
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.08611119974817055
          powers: {beta: 5}
        - coefficient: -1.1643409141983252
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.7585879269479288
          powers: {alpha: 3, beta: 1}
      - - coefficient: -0.1598341084150183
          powers: {beta: 1}
        - coefficient: -0.048290762083510616
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.17099629907497388
          powers: {beta: 1}
        - coefficient: -0.0314759794145526
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.17573094682224932
          powers: {beta: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cl_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.033951921232967634
          powers: {aileron: 1}
        - coefficient: 2.173417726773049
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.30412015358886846
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.009135486831869846
          powers: {aileron: 1}
      - - coefficient: 6.275844970593423
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.1292402298251763
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 2.060400844947933
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.023506425871494607
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.0031253942532729244
          powers: {aileron: 1}
      - - coefficient: 0.03144991501421238
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.003907039973118127
          powers: {aileron: 1}
        - coefficient: -0.0837197443324633
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.05029179635247984
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.11835988901776388
          powers: {beta: 6, aileron: 1}
      - - coefficient: -47.16473460134534
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.12387204303463117
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -2.45203524571723
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.17620928144678438
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.7916324870374809
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.062233786066474645
          powers: {aileron: 1}
        - coefficient: -0.63919076660901
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.023916994226712417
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cl_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.8301450456589539
          powers: {beta: 5, aileron: 1}
        - coefficient: 5.472296202443036
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 39.76783009743454
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -33.83567979320896
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2.2056409681545897
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.11634042829289112
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.2534846848235745
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -0.09987315836740342
          powers: {beta: 3, aileron: 1}
        - coefficient: -680.4578118373568
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -4.460374376345861
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1.441947236445613
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.25399403174350843
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.17381883410642077
          powers: {beta: 5, aileron: 1}
        - coefficient: 72.8182311882932
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -16.341984686664322
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -131.23526460761266
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 12.089436077685903
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.6637779614010364
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.7913497606862642
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.4830696126954857
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.11364859968280651
          powers: {beta: 3, aileron: 1}
        - coefficient: -8.864832238836987
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -797.8602773510304
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.08313513649795534
          powers: {beta: 5, aileron: 1}
        - coefficient: 18.86881100661337
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -1.508582848756918
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.1859715557764155
          powers: {beta: 1, aileron: 1}
        - coefficient: 99.58830746763742
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.6930107364093959
          powers: {beta: 3, aileron: 1}
        - coefficient: -245.12719004573728
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -20.43966418431355
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 192.01636995823674
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.625553977050678
          powers: {beta: 5, aileron: 1}
      - - coefficient: 176.95327242992903
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 44.91500935458196
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1234.8691167428778
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.11110564882511104
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.5294589377117591
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3138.8153212258235
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1.4848514322317685
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -121.81397838073813
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 1.6426657023463018
          powers: {beta: 1, aileron: 1}
        - coefficient: 13.27441678805061
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3.8600538097201262
          powers: {beta: 3, aileron: 1}
        - coefficient: -15.625122650203952
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -40.6364453262153
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -178.209537606627
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 3.381287180579816
          powers: {beta: 5, aileron: 1}
        - coefficient: 232.5097563738254
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 4.801235339184823
          powers: {beta: 1, aileron: 1}
        - coefficient: 115.24399396471479
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 13.201265157717964
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -4.6894682789547675
          powers: {beta: 3, aileron: 1}
        - coefficient: 906.247237030768
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -5.661037806480329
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cl_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.8301450456589539
          powers: {beta: 5, aileron: 1}
        - coefficient: -5.472296202443036
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -39.76783009743454
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 33.83567979320896
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -2.2056409681545897
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.11634042829289112
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.2534846848235745
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.09987315836740342
          powers: {beta: 3, aileron: 1}
        - coefficient: 680.4578118373568
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 4.460374376345861
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.441947236445613
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -0.25399403174350843
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.17381883410642077
          powers: {beta: 5, aileron: 1}
        - coefficient: -72.8182311882932
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 16.341984686664322
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 131.23526460761266
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -12.089436077685903
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.6637779614010364
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.7913497606862642
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.4830696126954857
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.11364859968280651
          powers: {beta: 3, aileron: 1}
        - coefficient: 8.864832238836987
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 797.8602773510304
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.08313513649795534
          powers: {beta: 5, aileron: 1}
        - coefficient: -18.86881100661337
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 1.508582848756918
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.1859715557764155
          powers: {beta: 1, aileron: 1}
        - coefficient: -99.58830746763742
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.6930107364093959
          powers: {beta: 3, aileron: 1}
        - coefficient: 245.12719004573728
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 20.43966418431355
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -192.01636995823674
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.625553977050678
          powers: {beta: 5, aileron: 1}
      - - coefficient: -176.95327242992903
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -44.91500935458196
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1234.8691167428778
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.11110564882511104
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.5294589377117591
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 3138.8153212258235
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1.4848514322317685
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 121.81397838073813
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -1.6426657023463018
          powers: {beta: 1, aileron: 1}
        - coefficient: -13.27441678805061
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 3.8600538097201262
          powers: {beta: 3, aileron: 1}
        - coefficient: 15.625122650203952
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 40.6364453262153
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 178.209537606627
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -3.381287180579816
          powers: {beta: 5, aileron: 1}
        - coefficient: -232.5097563738254
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -4.801235339184823
          powers: {beta: 1, aileron: 1}
        - coefficient: -115.24399396471479
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -13.201265157717964
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 4.6894682789547675
          powers: {beta: 3, aileron: 1}
        - coefficient: -906.247237030768
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 5.661037806480329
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
      blend: compact
      hold: rational
    - kind: polynomial
      name: Cl_aileron+-20sat
      terms:
      - coefficient: -0.06150239013908736
        powers: {aileron: 1}
      - coefficient: 0.34435953567032196
        powers: {alpha: 3, beta: 2, aileron: 1}
      - coefficient: -1.162779221535427
        powers: {alpha: 7, aileron: 1}
      - coefficient: -0.1316281661687706
        powers: {alpha: 1, aileron: 1}
      - coefficient: 6.066917434235194
        powers: {alpha: 6, aileron: 1}
      - coefficient: -0.7487560472133429
        powers: {alpha: 7, beta: 2, aileron: 1}
      - coefficient: 0.03449273707146746
        powers: {beta: 2, aileron: 1}
      - coefficient: 1.789180942856619
        powers: {alpha: 2, aileron: 1}
      - coefficient: -2.0283852734245906
        powers: {alpha: 5, beta: 2, aileron: 1}
      - coefficient: -6.901294489775116
        powers: {alpha: 3, aileron: 1}
      - coefficient: 12.91717499716094
        powers: {alpha: 4, aileron: 1}
      - coefficient: 2.4129248221519837
        powers: {alpha: 6, beta: 2, aileron: 1}
      - coefficient: -12.53548765946036
        powers: {alpha: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_aileron+-20pos
      terms:
      - coefficient: -57.41008820554836
        powers: {alpha: 6, beta: 1, aileron: 1}
      - coefficient: 271.8024998450302
        powers: {alpha: 4, beta: 3, aileron: 1}
      - coefficient: 16.848457044750205
        powers: {alpha: 7, beta: 1, aileron: 1}
      - coefficient: 64.4162076354248
        powers: {alpha: 5, beta: 1, aileron: 1}
      - coefficient: -24.359221486831032
        powers: {alpha: 4, beta: 1, aileron: 1}
      - coefficient: -276.8401883531382
        powers: {alpha: 4, beta: 5, aileron: 1}
      - coefficient: -93.43725603121972
        powers: {alpha: 7, beta: 3, aileron: 1}
      - coefficient: 559.1906320421748
        powers: {alpha: 5, beta: 5, aileron: 1}
      - coefficient: -46.27499941417196
        powers: {alpha: 3, beta: 3, aileron: 1}
      - coefficient: -3.8357600996472794
        powers: {alpha: 1, beta: 5, aileron: 1}
      - coefficient: 353.8727306558354
        powers: {alpha: 6, beta: 3, aileron: 1}
      - coefficient: 111.78560999198487
        powers: {alpha: 7, beta: 5, aileron: 1}
      - coefficient: 31.30240323184935
        powers: {alpha: 2, beta: 5, aileron: 1}
      - coefficient: -481.4815165076299
        powers: {alpha: 5, beta: 3, aileron: 1}
      - coefficient: -4.384201607568614
        powers: {alpha: 2, beta: 3, aileron: 1}
      - coefficient: -421.66622353324607
        powers: {alpha: 6, beta: 5, aileron: 1}
      - coefficient: 0.4886643736988251
        powers: {alpha: 1, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_aileron+-20neg
      terms:
      - coefficient: 57.41008820554836
        powers: {alpha: 6, beta: 1, aileron: 1}
      - coefficient: -271.8024998450302
        powers: {alpha: 4, beta: 3, aileron: 1}
      - coefficient: -16.848457044750205
        powers: {alpha: 7, beta: 1, aileron: 1}
      - coefficient: -64.4162076354248
        powers: {alpha: 5, beta: 1, aileron: 1}
      - coefficient: 24.359221486831032
        powers: {alpha: 4, beta: 1, aileron: 1}
      - coefficient: 276.8401883531382
        powers: {alpha: 4, beta: 5, aileron: 1}
      - coefficient: 93.43725603121972
        powers: {alpha: 7, beta: 3, aileron: 1}
      - coefficient: -559.1906320421748
        powers: {alpha: 5, beta: 5, aileron: 1}
      - coefficient: 46.27499941417196
        powers: {alpha: 3, beta: 3, aileron: 1}
      - coefficient: 3.8357600996472794
        powers: {alpha: 1, beta: 5, aileron: 1}
      - coefficient: -353.8727306558354
        powers: {alpha: 6, beta: 3, aileron: 1}
      - coefficient: -111.78560999198487
        powers: {alpha: 7, beta: 5, aileron: 1}
      - coefficient: -31.30240323184935
        powers: {alpha: 2, beta: 5, aileron: 1}
      - coefficient: 481.4815165076299
        powers: {alpha: 5, beta: 3, aileron: 1}
      - coefficient: 4.384201607568614
        powers: {alpha: 2, beta: 3, aileron: 1}
      - coefficient: 421.66622353324607
        powers: {alpha: 6, beta: 5, aileron: 1}
      - coefficient: -0.4886643736988251
        powers: {alpha: 1, beta: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, -0.016622183352326948]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_rudder+-10sat
      terms:
      - coefficient: 7.878708999370659
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: -17.88262750759873
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -0.3967439806241109
        powers: {alpha: 7, rudder: 1}
      - coefficient: 0.6945961012484269
        powers: {alpha: 6, rudder: 1}
      - coefficient: -10.200070894786148
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: -13.169712864976223
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -0.29850606638893
        powers: {alpha: 4, rudder: 1}
      - coefficient: 9.92059759444473
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 23.40978845590827
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.009142331595031207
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
      hold: rational
    - kind: polynomial
      name: Cl_rudder+-10pos
      terms:
      - coefficient: -3.1857171263593123
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: 0.28327083787650637
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 3.916376879556349
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 3.5730224284166683
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -0.35846267629800005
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
      hold: rational
    - kind: polynomial
      name: Cl_rudder+-10neg
      terms:
      - coefficient: 3.1857171263593123
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -0.28327083787650637
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -3.916376879556349
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: -3.5730224284166683
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 0.35846267629800005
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
      hold: rational
    - kind: polynomial
      name: Cl_rudder+-30sat
      terms:
      - coefficient: 1.627834198585544
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 0.016091048600938403
        powers: {rudder: 1}
      - coefficient: -2.6217175337583263
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: -0.035617698339662635
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.14614310637894926
        powers: {alpha: 7, rudder: 1}
      - coefficient: -0.26493835214426315
        powers: {alpha: 6, rudder: 1}
      - coefficient: -1.585872433027731
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 2.7697766478950627
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -0.03290548363074731
        powers: {beta: 4, rudder: 1}
      - coefficient: -1.1238065200791052
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 0.946419968127838
        powers: {alpha: 3, beta: 4, rudder: 1}
      - coefficient: 0.1374765748159289
        powers: {alpha: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_rudder+-30pos
      terms:
      - coefficient: -0.005776214535873916
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 4.655280340029901
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -0.7590291693984312
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -1.8008653357205129
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: -2.688796584806348
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 0.6661779107558798
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: 0.010855125479444094
        powers: {beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_rudder+-30neg
      terms:
      - coefficient: 0.005776214535873916
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -4.655280340029901
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: 0.7590291693984312
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 1.8008653357205129
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: 2.688796584806348
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: -0.6661779107558798
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -0.010855125479444094
        powers: {beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      hold: rational
    - kind: blended
      name: Cl_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.3404273058242252
          powers: {p_hat: 1}
      - - coefficient: -0.35587518101965293
          powers: {p_hat: 1}
        - coefficient: 0.5243966578222963
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 8.747200798743693
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 65.10291690892117
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 4.423094917540338e-06
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 0.002942506052316292
          powers: {alpha: 3, p_hat: 3}
        - coefficient: -0.0002953980007477355
          powers: {alpha: 1, p_hat: 5}
        - coefficient: -0.19652070634780144
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 0.00028375570097954205
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -0.018951026186960353
          powers: {alpha: 2, p_hat: 5}
      - - coefficient: -35.349487385933735
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 3.709005410990444
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -0.04978277825643298
          powers: {p_hat: 1}
        - coefficient: -380.4165512016058
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 0.014263413619727676
          powers: {p_hat: 7}
        - coefficient: -0.0003104098297778347
          powers: {p_hat: 5}
        - coefficient: 2.0103442404435806e-06
          powers: {p_hat: 3}
        - coefficient: -0.0016356589038095438
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 0.21938840038125265
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -8.919269884604123
          powers: {alpha: 2, p_hat: 7}
      - - coefficient: -0.09996164459975987
          powers: {p_hat: 1}
        - coefficient: -1.5017186850800561
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 97.73406535441676
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -13.767711064206726
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -2.6359036934231003e-05
          powers: {p_hat: 5}
        - coefficient: 1.755341853481019e-07
          powers: {p_hat: 3}
        - coefficient: 0.0011851259602687861
          powers: {p_hat: 7}
        - coefficient: 1.4878452549614999e-05
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 0.008437987906881838
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -0.763728040339735
          powers: {alpha: 2, p_hat: 7}
      - - coefficient: -0.24116246117922305
          powers: {p_hat: 1}
        - coefficient: 16.26954428694473
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -109.14525946805344
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -64.8752564797833
          powers: {alpha: 3, p_hat: 2}
        - coefficient: -3.949753056191475
          powers: {alpha: 2, p_hat: 2}
      - - coefficient: -0.1437207552262868
          powers: {p_hat: 1}
        - coefficient: 0.32285021636568
          powers: {p_hat: 2}
        - coefficient: 1.6081319179904092
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -3265561.5260999203
          powers: {alpha: 1, p_hat: 7}
        - coefficient: 3.2671584041899964
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -12.238831637751078
          powers: {p_hat: 3}
        - coefficient: 847.0961804631274
          powers: {p_hat: 5}
        - coefficient: -773.6290952866493
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -641.3747550766383
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 82287.07823407311
          powers: {alpha: 1, p_hat: 5}
      - - coefficient: -67.6860718507157
          powers: {p_hat: 3}
        - coefficient: 4216.8446680355955
          powers: {p_hat: 5}
        - coefficient: 14428.867680149537
          powers: {alpha: 1, p_hat: 5}
        - coefficient: 0.5481743700935272
          powers: {p_hat: 2}
        - coefficient: 0.048695075401375874
          powers: {p_hat: 1}
        - coefficient: 289878.2534703058
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -10.070981080930942
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -22527547.39482305
          powers: {alpha: 2, p_hat: 7}
        - coefficient: 0.7326523443325231
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -249.80130937162852
          powers: {alpha: 1, p_hat: 3}
      - - coefficient: -115.12122491990621
          powers: {p_hat: 3}
        - coefficient: 0.6033956424665782
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 0.22874733607632994
          powers: {p_hat: 1}
        - coefficient: 12481.298112445877
          powers: {p_hat: 5}
        - coefficient: 0.17702015359254997
          powers: {p_hat: 2}
        - coefficient: -0.3910100996072979
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -443332.646260503
          powers: {p_hat: 7}
        - coefficient: 583.7939452720697
          powers: {alpha: 3, p_hat: 3}
        - coefficient: -42.80708585200938
          powers: {alpha: 2, p_hat: 3}
      - - coefficient: 0.5576898872540508
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 0.4008166121316628
          powers: {p_hat: 1}
        - coefficient: -124.59755777488921
          powers: {p_hat: 3}
        - coefficient: 12847.970927866252
          powers: {p_hat: 5}
        - coefficient: -441032.9268387931
          powers: {p_hat: 7}
        - coefficient: -0.4714262241072548
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -10.18577613846097
          powers: {alpha: 1, p_hat: 3}
      - - coefficient: 0.5269664401134502
          powers: {p_hat: 1}
        - coefficient: -138.85500140856712
          powers: {p_hat: 3}
        - coefficient: 14402.055483238324
          powers: {p_hat: 5}
        - coefficient: -1.6883507039308836
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -495845.02904466866
          powers: {p_hat: 7}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cl_r_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 1.5585540053420528
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.1307140367975943
          powers: {r_hat: 1}
        - coefficient: 0.8218347393055608
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -8.849989458500213
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 0.33667344979307096
          powers: {r_hat: 1}
        - coefficient: 1.3960789383084555
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -15.958286195549562
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -149.99428240600113
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 0.005545550898072743
          powers: {r_hat: 7}
        - coefficient: -0.0001286261514831817
          powers: {r_hat: 5}
        - coefficient: 8.776202298736724e-07
          powers: {r_hat: 3}
        - coefficient: -0.0005405263418547461
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 0.07922133231343109
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -3.415539512509632
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: 0.3844983945221046
          powers: {r_hat: 1}
        - coefficient: 0.24651256126302631
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.4379851175173737
          powers: {r_hat: 1}
        - coefficient: -1.4252332500533844
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 0.1704818341247315
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 18266.737084707544
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -1968106.2593008997
          powers: {alpha: 3, r_hat: 5}
        - coefficient: -62.12587543361108
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -32946192.363942336
          powers: {alpha: 3, r_hat: 7}
        - coefficient: -330097.6391415169
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 8398657.759870116
          powers: {alpha: 2, r_hat: 7}
        - coefficient: 2154.1966157167817
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: 0.19039835912378095
          powers: {r_hat: 1}
        - coefficient: -2.267125797464621
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 891460792.1373476
          powers: {alpha: 3, r_hat: 7}
        - coefficient: 524.7660058869214
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -36578.0044873863
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -5078.9411716228615
          powers: {r_hat: 5}
        - coefficient: 77248.61410959544
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -18684508.087129246
          powers: {alpha: 3, r_hat: 5}
        - coefficient: 200147.82012410893
          powers: {r_hat: 7}
        - coefficient: 37.352198371510006
          powers: {r_hat: 3}
      - - coefficient: 9156.405768637896
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -1.0545293021764683
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 121022.71202961942
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 6786149.225089361
          powers: {alpha: 1, r_hat: 7}
        - coefficient: 615.016634245849
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -1203.5404175741173
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 545955.01128903
          powers: {r_hat: 7}
        - coefficient: 100.38736404859651
          powers: {r_hat: 3}
        - coefficient: -14831.941077724863
          powers: {r_hat: 5}
        - coefficient: -158471.18107782034
          powers: {alpha: 1, r_hat: 5}
      - - coefficient: 92.04793026019681
          powers: {r_hat: 3}
        - coefficient: -914.5191854283406
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -25726700.791136675
          powers: {alpha: 3, r_hat: 7}
        - coefficient: -2.3629150858615
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 0.6230258814454697
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 16214.913551483889
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 1686676.189678399
          powers: {alpha: 1, r_hat: 7}
        - coefficient: -0.3005174285067125
          powers: {r_hat: 1}
        - coefficient: -25662.334456536606
          powers: {r_hat: 5}
        - coefficient: 1109123.4281198105
          powers: {r_hat: 7}
      - - coefficient: -14.114838972309725
          powers: {r_hat: 3}
        - coefficient: 3286.9296279797873
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -332.2587859011749
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -0.24059554172267666
          powers: {r_hat: 1}
        - coefficient: -1883518.5446916157
          powers: {alpha: 3, r_hat: 7}
        - coefficient: 4075.613411138971
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -0.005703593109071604
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -0.15957106702257287
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 1163532.3337039924
          powers: {r_hat: 7}
        - coefficient: -23337.473856965164
          powers: {r_hat: 5}
      - - coefficient: -13.976399253117954
          powers: {r_hat: 3}
        - coefficient: -0.2425654554207995
          powers: {r_hat: 1}
        - coefficient: 1160204.4723008792
          powers: {r_hat: 7}
        - coefficient: -23336.239843016807
          powers: {r_hat: 5}
        - coefficient: -0.035820499108618654
          powers: {r_hat: 2}
        - coefficient: 7.386221067120973
          powers: {r_hat: 4}
        - coefficient: -364.11730606342326
          powers: {r_hat: 6}
        - coefficient: -399049.64084125316
          powers: {alpha: 3, r_hat: 5}
        - coefficient: -97404.06659686263
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -317030.03427871823
          powers: {alpha: 1, r_hat: 7}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      scale: 1.0
      blend: compact
      hold: rational
    Cm:
    - kind: blended
      name: Cm_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 1.4956661571069942
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.31280764541821526
          powers: {}
        - coefficient: -1.7588210311936001
          powers: {alpha: 1}
        - coefficient: -0.9902904738579538
          powers: {beta: 2}
        - coefficient: 0.6066740057875496
          powers: {beta: 4}
        - coefficient: -0.8245479974121201
          powers: {alpha: 2}
        - coefficient: 3.1814798775634414
          powers: {alpha: 1, beta: 4}
        - coefficient: -23.80216940948814
          powers: {alpha: 3}
        - coefficient: -0.03834201071172476
          powers: {beta: 6}
        - coefficient: 834.9779786409676
          powers: {alpha: 3, beta: 2}
        - coefficient: -96.56302004122551
          powers: {alpha: 2, beta: 2}
        - coefficient: 277.33676822646
          powers: {alpha: 3, beta: 4}
        - coefficient: -111.5069418484452
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.4455798633474469
          powers: {alpha: 1, beta: 6}
      - - coefficient: -1.6246678980262954
          powers: {alpha: 1}
        - coefficient: -1.0854503095590384
          powers: {beta: 2}
        - coefficient: 0.045054960648681495
          powers: {}
        - coefficient: 0.7086691681775003
          powers: {beta: 4}
        - coefficient: 2.9329272899172922
          powers: {alpha: 2}
        - coefficient: -0.4421369106912036
          powers: {alpha: 1, beta: 2}
        - coefficient: 1.0827642919266394
          powers: {alpha: 1, beta: 4}
        - coefficient: -20.111764357288628
          powers: {alpha: 2, beta: 2}
        - coefficient: 57.67523519016631
          powers: {alpha: 2, beta: 4}
        - coefficient: 12.109960777391642
          powers: {alpha: 3}
        - coefficient: -420.54149481865596
          powers: {alpha: 3, beta: 2}
        - coefficient: -14.10305609388378
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.050837208024954256
          powers: {beta: 6}
        - coefficient: -74.42471135286236
          powers: {alpha: 3, beta: 6}
      - - coefficient: -1.709437814982932
          powers: {beta: 2}
        - coefficient: -0.9524003140836614
          powers: {alpha: 1}
        - coefficient: -0.09619084692063082
          powers: {}
        - coefficient: 1.9032531430648054
          powers: {beta: 4}
        - coefficient: -0.9008419056535891
          powers: {alpha: 2}
        - coefficient: -1.3750105263719554
          powers: {alpha: 1, beta: 6}
        - coefficient: -76.82257475455773
          powers: {alpha: 2, beta: 2}
        - coefficient: 18.278579129335508
          powers: {alpha: 3}
        - coefficient: 175.077135513298
          powers: {alpha: 2, beta: 4}
        - coefficient: -1183.6377240348654
          powers: {alpha: 3, beta: 2}
        - coefficient: -12.19459413567647
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.12003417388462921
          powers: {beta: 6}
        - coefficient: 22.83831580400248
          powers: {alpha: 1, beta: 4}
        - coefficient: 2576.350163561114
          powers: {alpha: 3, beta: 4}
      - - coefficient: -0.37458089467109495
          powers: {}
        - coefficient: -3.1447208380063496
          powers: {alpha: 1}
        - coefficient: -1.2242663031952612
          powers: {beta: 2}
        - coefficient: 15.117002589894643
          powers: {alpha: 1, beta: 2}
        - coefficient: 1.612427047798355
          powers: {beta: 4}
        - coefficient: -34.15609878973911
          powers: {alpha: 3}
        - coefficient: -20.700152193534255
          powers: {alpha: 1, beta: 4}
        - coefficient: 11.25709997619309
          powers: {alpha: 2}
        - coefficient: -983.1454207056848
          powers: {alpha: 3, beta: 2}
        - coefficient: 38.27646618176773
          powers: {alpha: 2, beta: 2}
        - coefficient: -125.61488479842957
          powers: {alpha: 2, beta: 4}
        - coefficient: 2232.3901041229715
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.10105284899648004
          powers: {beta: 6}
        - coefficient: 0.852761553998713
          powers: {alpha: 1, beta: 6}
      - - coefficient: -0.5988153825867855
          powers: {}
        - coefficient: -1.6732531468173748
          powers: {alpha: 1}
        - coefficient: -0.3777106854912459
          powers: {beta: 2}
        - coefficient: 9.0955307402941
          powers: {alpha: 2}
        - coefficient: 7.706955968242587
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.44253895121077047
          powers: {beta: 4}
        - coefficient: -11.419912840462521
          powers: {alpha: 1, beta: 4}
        - coefficient: -130.18147778307608
          powers: {alpha: 2, beta: 2}
        - coefficient: 225.64441547902385
          powers: {alpha: 2, beta: 4}
        - coefficient: -54.985525882979154
          powers: {alpha: 3}
        - coefficient: 0.770926156665948
          powers: {alpha: 1, beta: 6}
        - coefficient: 1045.8999875358993
          powers: {alpha: 3, beta: 2}
        - coefficient: -1970.7347405309933
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.03950513456101435
          powers: {beta: 6}
      - - coefficient: -0.6757805798086297
          powers: {}
        - coefficient: -0.2356415075002061
          powers: {alpha: 1}
        - coefficient: -0.24802114709367568
          powers: {beta: 2}
        - coefficient: 3.117194426623061
          powers: {alpha: 2}
        - coefficient: -19.38273845319049
          powers: {alpha: 3}
        - coefficient: 0.102978841090904
          powers: {beta: 4}
        - coefficient: 1.02840546242368
          powers: {alpha: 1, beta: 6}
        - coefficient: 111.36358224409025
          powers: {alpha: 3, beta: 2}
        - coefficient: -15.578981457922831
          powers: {alpha: 2, beta: 2}
        - coefficient: 2.097370382599443
          powers: {alpha: 2, beta: 5}
        - coefficient: 25.016243502380018
          powers: {alpha: 3, beta: 5}
        - coefficient: -2.0449053964003365
          powers: {alpha: 1, beta: 4}
        - coefficient: -122.22991909575626
          powers: {alpha: 3, beta: 6}
        - coefficient: 26.6709002786477
          powers: {alpha: 2, beta: 4}
      - - coefficient: -0.7472320563052305
          powers: {}
        - coefficient: -0.5157149820052402
          powers: {alpha: 1}
        - coefficient: -0.19003076090827253
          powers: {beta: 2}
        - coefficient: 0.5487800176944011
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.4366024715767067
          powers: {alpha: 2}
        - coefficient: -2.3794162545787647
          powers: {alpha: 2, beta: 4}
        - coefficient: -3.258115779297413
          powers: {alpha: 2, beta: 5}
        - coefficient: 13.362764439253633
          powers: {alpha: 3}
        - coefficient: -0.4272664813713654
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.0802965126067268
          powers: {beta: 5}
        - coefficient: -35.714596777302305
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.0011978777845561626
          powers: {beta: 4}
        - coefficient: 0.022567636011793187
          powers: {beta: 3}
        - coefficient: 19.123598189618246
          powers: {alpha: 3, beta: 3}
      - - coefficient: -0.8942110865257014
          powers: {}
        - coefficient: -0.9912060590845326
          powers: {alpha: 1}
        - coefficient: 0.3852586443555523
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.1326666866460107
          powers: {alpha: 2}
        - coefficient: -0.07087995668009169
          powers: {beta: 2}
        - coefficient: -0.1496210604536184
          powers: {beta: 5}
        - coefficient: -7.231173617590217
          powers: {alpha: 2, beta: 2}
        - coefficient: 26.973210305139954
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.04212336082339806
          powers: {alpha: 1, beta: 1}
        - coefficient: 37.21096897408192
          powers: {alpha: 2, beta: 4}
        - coefficient: -1.583183262203701
          powers: {alpha: 1, beta: 2}
        - coefficient: 14.00111146883035
          powers: {alpha: 3, beta: 4}
        - coefficient: 5.812608957640456
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.1639507716537902
          powers: {beta: 4}
      - - coefficient: -1.1606556077866925
          powers: {}
        - coefficient: -1.4538895870609956
          powers: {alpha: 1}
        - coefficient: 2.061489937899321
          powers: {beta: 4}
        - coefficient: 3.4492411788320285
          powers: {alpha: 1, beta: 4}
        - coefficient: 20.282809895941178
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.5215582237699589
          powers: {beta: 2}
        - coefficient: -0.06898026541054779
          powers: {beta: 5}
        - coefficient: 2.869536297592403
          powers: {alpha: 1, beta: 2}
        - coefficient: -39.322592609923596
          powers: {alpha: 2, beta: 4}
        - coefficient: 10.479519035632773
          powers: {alpha: 3, beta: 3}
        - coefficient: -0.04845448264731724
          powers: {beta: 1}
        - coefficient: 6.320760865253069
          powers: {alpha: 3}
        - coefficient: -0.30636806409335554
          powers: {alpha: 2, beta: 1}
        - coefficient: -0.26404113334432466
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.5021163515272746
          powers: {}
        - coefficient: 2.1477953913890873
          powers: {beta: 4}
        - coefficient: -1.9048899478810173
          powers: {alpha: 1}
        - coefficient: 1.742641440444494
          powers: {alpha: 1, beta: 4}
        - coefficient: 6.880141634249066
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.5439821632000698
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.8054841747217609
          powers: {beta: 2}
        - coefficient: -11.69360968037686
          powers: {alpha: 2, beta: 2}
        - coefficient: -23.950737227436043
          powers: {alpha: 3, beta: 1}
        - coefficient: 58.2319960851782
          powers: {alpha: 2, beta: 4}
        - coefficient: -31.520149855946798
          powers: {alpha: 3}
        - coefficient: -6.380385234733122
          powers: {alpha: 2}
        - coefficient: 69.14365656173688
          powers: {alpha: 3, beta: 2}
        - coefficient: -6.386240121008712
          powers: {alpha: 3, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_elevator-30
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.8461961307195341
          powers: {elevator: 1}
        - coefficient: -249.6975775846445
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2.542249458183445
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.2329508457919272
          powers: {alpha: 1, elevator: 1}
        - coefficient: -79.30174383402608
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -5.995219291652385
          powers: {beta: 4, elevator: 1}
        - coefficient: 44.32390716202713
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.1358136693213353
          powers: {beta: 1, elevator: 1}
        - coefficient: -73.43994902078458
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 110.104094932334
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.5845135870330371
          powers: {elevator: 1}
        - coefficient: -0.2030022130691387
          powers: {beta: 1, elevator: 1}
        - coefficient: 1.5812311386326026
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.025979063621306
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.5218943018585738
          powers: {beta: 5, elevator: 1}
        - coefficient: -5.317196961561564
          powers: {beta: 4, elevator: 1}
        - coefficient: 154.90404178740368
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -5.778136316008758
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 7.847746197485163
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.5603610826316272
          powers: {beta: 3, elevator: 1}
      - - coefficient: -0.35894069553046565
          powers: {elevator: 1}
        - coefficient: -23.50345666874295
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.9242838442207166
          powers: {alpha: 1, elevator: 1}
        - coefficient: 19.985011447727192
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.640198984173071
          powers: {beta: 5, elevator: 1}
        - coefficient: 64.34036788105273
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -34.921284248449965
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 408.6465526446843
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -1.3796657160813102
          powers: {beta: 4, elevator: 1}
        - coefficient: -123.18621673181205
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.3356250205851519
          powers: {elevator: 1}
        - coefficient: 14.989276914709775
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.172823099960457
          powers: {beta: 4, elevator: 1}
        - coefficient: -14.83196219030443
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 8.806676896546012
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.8964541222144917
          powers: {beta: 2, elevator: 1}
        - coefficient: -1218.175219515814
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 2078.4928612941567
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.14628864618617515
          powers: {beta: 3, elevator: 1}
        - coefficient: -90.49429756321007
          powers: {alpha: 2, beta: 5, elevator: 1}
      - - coefficient: -0.32347204504564586
          powers: {elevator: 1}
        - coefficient: -1.8620431322146134
          powers: {alpha: 2, elevator: 1}
        - coefficient: 6995.94821263468
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.19781406274053318
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.07273359604838708
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.6136710748712739
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.694542729956093
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.947979353371927
          powers: {beta: 4, elevator: 1}
        - coefficient: -5.813882998347119
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -2343.6282684114876
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.6330289065041736
          powers: {elevator: 1}
        - coefficient: 2.9878796598406274
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.301879398094353
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.048954023382258
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.971722814809167
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.2070477625630343
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.5330529969787606
          powers: {beta: 5, elevator: 1}
        - coefficient: 7.506807083954928
          powers: {alpha: 2, elevator: 1}
        - coefficient: -82.83791456363765
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 6.750554973530526
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.78808659778381
          powers: {elevator: 1}
        - coefficient: 3.5120072024112936
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.4574974868600758
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.061214973847856
          powers: {beta: 5, elevator: 1}
        - coefficient: -4.815269884184375
          powers: {beta: 4, elevator: 1}
        - coefficient: -20.244695501601125
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 34.54155064664629
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2.072850223175618
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -229.64280294310123
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 20.336482897141078
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.8132913183278996
          powers: {elevator: 1}
        - coefficient: -1.6404241823678902
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.45614259396931156
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.5343436989721269
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 3.0106809230401783
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2.8484803267061993
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.7345129392576046
          powers: {alpha: 1, elevator: 1}
        - coefficient: -25.927082319484068
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.9215654477193169
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.5931909936302076
          powers: {alpha: 1, beta: 3, elevator: 1}
      - - coefficient: -0.7449302810474583
          powers: {elevator: 1}
        - coefficient: 1.9330753893936614
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.7237243538843487
          powers: {beta: 5, elevator: 1}
        - coefficient: -547.4042442262362
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.480186036350908
          powers: {alpha: 1, elevator: 1}
        - coefficient: -53.083530594061074
          powers: {alpha: 3, elevator: 1}
        - coefficient: 16.953828075323585
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 384.49034410001605
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.09879098334089302
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.9627234176805002
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.7073272493651114
          powers: {elevator: 1}
        - coefficient: 7.526351525979051
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.7700342665076263
          powers: {beta: 3, elevator: 1}
        - coefficient: 58.07556503522377
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 129.66639191018461
          powers: {alpha: 3, elevator: 1}
        - coefficient: 4.4656555236099935
          powers: {alpha: 1, elevator: 1}
        - coefficient: 38.61986405479641
          powers: {alpha: 2, elevator: 1}
        - coefficient: -28.793859528280326
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -17.307958437155165
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -1511.1062692366093
          powers: {alpha: 3, beta: 6, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_elevator-20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.39655312074492916
          powers: {elevator: 1}
        - coefficient: 12.71021425724104
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -3.9111165738237386
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.6483014782593313
          powers: {beta: 2, elevator: 1}
        - coefficient: 72.59369374862365
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 9.101725108504974
          powers: {beta: 4, elevator: 1}
        - coefficient: 29.349560773967575
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -43.62464395042999
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.16520364506257076
          powers: {beta: 1, elevator: 1}
        - coefficient: -52.79004822452817
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.9624202892099352
          powers: {elevator: 1}
        - coefficient: -10875.862499704235
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -2.701899326168563
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.117439964403377
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.976649653974949
          powers: {beta: 5, elevator: 1}
        - coefficient: 6.9330473288284695
          powers: {beta: 4, elevator: 1}
        - coefficient: 32.821430575775985
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.730831400701768
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.33760375019830413
          powers: {beta: 1, elevator: 1}
        - coefficient: 6125.813465647539
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -1.2150624640211476
          powers: {elevator: 1}
        - coefficient: 4.637788391495791
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.6452784750871996
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.3530062565061545
          powers: {beta: 5, elevator: 1}
        - coefficient: -1123.0281436643788
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -7.521033663461459
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 37.659227450443844
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -16.589546705537174
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.46050132127742127
          powers: {beta: 3, elevator: 1}
        - coefficient: -68.99249666373466
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -1.287709266085891
          powers: {elevator: 1}
        - coefficient: 121.38664570906334
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 54.343128931833085
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.990183852447659
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.8919592786422089
          powers: {alpha: 1, elevator: 1}
        - coefficient: -14.068963955664076
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -6.226464998427574
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2038.5787778256718
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 2438.1737870504526
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -198.89472567849657
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.9847150875532534
          powers: {elevator: 1}
        - coefficient: 2.5011294367531676
          powers: {alpha: 1, elevator: 1}
        - coefficient: 199.46461299541917
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -28.978453759351854
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.7223095983403471
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.6431075144115032
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.43870470254550237
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2021.8395298758574
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 1.506144959282229
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -6186.2003282901505
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -0.20861807756896303
          powers: {elevator: 1}
        - coefficient: 3.6796926503190264
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.168974415865496
          powers: {beta: 2, elevator: 1}
        - coefficient: 5.977618289373647
          powers: {beta: 4, elevator: 1}
        - coefficient: -15.355815403943433
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 17.137006663355827
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 22.71115396833451
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.6979680075257342
          powers: {beta: 5, elevator: 1}
        - coefficient: -111.54320502111429
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.3552396498450836
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: 3.0421169171748295
          powers: {alpha: 1, elevator: 1}
        - coefficient: -6.260427161001678
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.3487136944311463
          powers: {elevator: 1}
        - coefficient: 8.488201800309687
          powers: {beta: 4, elevator: 1}
        - coefficient: 96.28639911472264
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.1355022914432167
          powers: {beta: 5, elevator: 1}
        - coefficient: -12.140144223775952
          powers: {alpha: 2, elevator: 1}
        - coefficient: 88.91854895854001
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -22.92914739487915
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.36560694382000825
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: 0.616216772276957
          powers: {elevator: 1}
        - coefficient: -3.7056512830648427
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.8452109019106349
          powers: {beta: 5, elevator: 1}
        - coefficient: 4.207389311817628
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.378585845846036
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 2.0057365809112806
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -5.533800374599285
          powers: {alpha: 2, elevator: 1}
        - coefficient: 97.63497811837284
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2.0896719402598176
          powers: {alpha: 1, elevator: 1}
        - coefficient: 675.3509957706744
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -65.14495280991902
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.4924245954369598
          powers: {elevator: 1}
        - coefficient: -12.140567386349987
          powers: {alpha: 2, elevator: 1}
        - coefficient: -51.557245863407935
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 419.7807058792829
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -384.875819849342
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 1.8668107012292845
          powers: {beta: 5, elevator: 1}
        - coefficient: 25.469614578970987
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.45868104618658556
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.1731962924468644
          powers: {beta: 2, elevator: 1}
      - - coefficient: -15.055182036813967
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.3128355970644863
          powers: {elevator: 1}
        - coefficient: -14.744893203507079
          powers: {alpha: 2, elevator: 1}
        - coefficient: -170.82455310412615
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.4092569716824361
          powers: {beta: 5, elevator: 1}
        - coefficient: 2328.8301224608254
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 11.667675917964393
          powers: {beta: 2, elevator: 1}
        - coefficient: -20.601383313709107
          powers: {beta: 4, elevator: 1}
        - coefficient: 99.96985128442766
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -903.0807116320304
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_elevator-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.7023076236011697
          powers: {elevator: 1}
        - coefficient: 2.673399415464655
          powers: {beta: 5, elevator: 1}
        - coefficient: 69.51966105350682
          powers: {alpha: 2, elevator: 1}
        - coefficient: -491.6150611481379
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.609730176837193
          powers: {beta: 2, elevator: 1}
        - coefficient: -53.68247202680353
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -31.137306756635
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 51.65061084635256
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -7.256313225634854
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.35681620250903145
          powers: {elevator: 1}
        - coefficient: 2.6388959663251637
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.6212045681053058
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.2628536401795554
          powers: {beta: 6, elevator: 1}
        - coefficient: 116.56795015126306
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -13.134643084424882
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -157.71856693775047
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 32.20917452497741
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -17.254830855175236
          powers: {alpha: 2, elevator: 1}
        - coefficient: -19.001640344653854
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.22796411478842718
          powers: {elevator: 1}
        - coefficient: 0.8721010165271815
          powers: {alpha: 1, elevator: 1}
        - coefficient: 7.038794361070308
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -10.5517355926195
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.13967979994731072
          powers: {beta: 1, elevator: 1}
        - coefficient: -124.96916069461656
          powers: {alpha: 3, elevator: 1}
        - coefficient: -24.760303789782018
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1.4789847292986242
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.650937702348595
          powers: {beta: 4, elevator: 1}
        - coefficient: -830.4905361364982
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -2.356866577513933
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.5370926946063657
          powers: {beta: 2, elevator: 1}
        - coefficient: 16.15662002104845
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.06743780807990978
          powers: {elevator: 1}
        - coefficient: -2.1531712352379473
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.22911152399246715
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.818063074205899
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.6880930697758777
          powers: {alpha: 1, elevator: 1}
        - coefficient: 20.106716917940112
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -9.369200682712354
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.17142553108599054
          powers: {elevator: 1}
        - coefficient: 0.46787599555030635
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.132955391017036
          powers: {alpha: 1, elevator: 1}
        - coefficient: -34.83351946495998
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.41141557030028986
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.850477573980794
          powers: {beta: 4, elevator: 1}
        - coefficient: 318.10043003531587
          powers: {alpha: 3, elevator: 1}
        - coefficient: 70.83734282138408
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.19422125731459539
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.3293673264924952
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.4878772282184887
          powers: {elevator: 1}
        - coefficient: 2.7357404601579116
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.7747829226132459
          powers: {alpha: 1, elevator: 1}
        - coefficient: 13.59024260434602
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -19.56611003916717
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2.0299069897394855
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.296248959436304
          powers: {beta: 3, elevator: 1}
        - coefficient: -19.371236904970104
          powers: {alpha: 2, elevator: 1}
        - coefficient: -83.34115350722324
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.679807777511172
          powers: {elevator: 1}
        - coefficient: 4.867489705133436
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.7912654484391926
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.863734932206171
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.2820140205414208
          powers: {alpha: 1, elevator: 1}
        - coefficient: -21.355572601395835
          powers: {alpha: 3, elevator: 1}
        - coefficient: -694.7709158269453
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.09753023664452273
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.07189137384785986
          powers: {beta: 3, elevator: 1}
        - coefficient: 12.736523982643318
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.7155168985371017
          powers: {elevator: 1}
        - coefficient: 5.5623090289266806
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.4411784447912255
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.6261090390184915
          powers: {alpha: 2, elevator: 1}
        - coefficient: -5.510367252039255
          powers: {beta: 4, elevator: 1}
        - coefficient: -5.065598007727549
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1214.7153524289754
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -87.06065257529035
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 199.5372166731679
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -55.70996297048469
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 3.5985523415598273
          powers: {alpha: 1, elevator: 1}
        - coefficient: 22.936419532519555
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.6277730542851896
          powers: {beta: 2, elevator: 1}
        - coefficient: -15.553101855234418
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 48.9199109644568
          powers: {alpha: 3, elevator: 1}
        - coefficient: 26.2158240411228
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.16948168310972328
          powers: {elevator: 1}
        - coefficient: -29.738664890448025
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -200.18513341244943
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 593.122177647791
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 2.9950659042531016
          powers: {elevator: 1}
        - coefficient: 16.832631938222235
          powers: {alpha: 1, elevator: 1}
        - coefficient: 6.878906814917934
          powers: {alpha: 2, elevator: 1}
        - coefficient: 119.63214067238405
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -6.368386915057014
          powers: {beta: 2, elevator: 1}
        - coefficient: -262.9369395495622
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -80.63219690809755
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 10.566756948194595
          powers: {beta: 4, elevator: 1}
        - coefficient: -155.59439457751066
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 129.66995746385768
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_elevator+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -19468.479812476427
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -1.782963052389001
          powers: {beta: 5, elevator: 1}
        - coefficient: -560.7197078861242
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1090.5062186315006
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1.8596889062893474
          powers: {beta: 4, elevator: 1}
        - coefficient: 10256.659020807569
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.8459278426120755
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.059876007679866866
          powers: {elevator: 1}
      - - coefficient: -2.553691946298539
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -1.0753314871913482
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.03648606109833974
          powers: {elevator: 1}
        - coefficient: 9.719106533369489
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.1924409722172022
          powers: {beta: 2, elevator: 1}
        - coefficient: -20.1408617963335
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 15.164464732902825
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 63.58047803161628
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 5.883926604151307
          powers: {beta: 4, elevator: 1}
        - coefficient: -58.50359814040235
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: -39.53148946388256
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.03235531221148159
          powers: {elevator: 1}
        - coefficient: 17.30706464100569
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.04614090058877828
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.4853516671131968
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.12560945247775962
          powers: {beta: 1, elevator: 1}
        - coefficient: 5.206717133908143
          powers: {beta: 4, elevator: 1}
        - coefficient: -1571.9350182965125
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 0.8420642787748004
          powers: {alpha: 1, elevator: 1}
        - coefficient: 588.7946152790823
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -1.2688329904826001
          powers: {beta: 2, elevator: 1}
        - coefficient: 95.74555521157333
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1.4808874861000514
          powers: {beta: 4, elevator: 1}
        - coefficient: 17.208958806415882
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 6.149923858800958
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.05467644134761466
          powers: {elevator: 1}
        - coefficient: 0.8874608673334649
          powers: {beta: 5, elevator: 1}
        - coefficient: -72.10937628092952
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -24.58213804783039
          powers: {alpha: 2, elevator: 1}
        - coefficient: -34.376571979066824
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.0033154752599357943
          powers: {elevator: 1}
        - coefficient: -3.3272269266871093
          powers: {beta: 6, elevator: 1}
        - coefficient: -34.81908407544241
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.41385281704790644
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.9857000616865802
          powers: {alpha: 1, elevator: 1}
        - coefficient: -8.092320971669357
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 398.5479974128513
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 5.232830577430237
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 18.238364494226477
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -32.50193631231955
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.3009316717940706
          powers: {elevator: 1}
        - coefficient: -0.697909132963035
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.8249326280742287
          powers: {alpha: 2, elevator: 1}
        - coefficient: 2.4821377638477826
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.872645935557831
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -7.4588044744461355
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -2.816396786143774
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -5.680520121629682
          powers: {beta: 4, elevator: 1}
        - coefficient: -99.54798662971129
          powers: {alpha: 3, elevator: 1}
        - coefficient: 914.2152940832311
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -0.5367307036479199
          powers: {elevator: 1}
        - coefficient: -1.7939335526083355
          powers: {alpha: 1, elevator: 1}
        - coefficient: -81.14787639915664
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.9485709705717017
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.2752051895555226
          powers: {alpha: 2, elevator: 1}
        - coefficient: 2.9565297272447775
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.428155041133634
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 4.454195528904145
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -5.834533376350258
          powers: {beta: 4, elevator: 1}
        - coefficient: 148.7874280477667
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.6065523956742613
          powers: {elevator: 1}
        - coefficient: -1.4469325831950737
          powers: {beta: 5, elevator: 1}
        - coefficient: 1.935503214777951
          powers: {alpha: 1, elevator: 1}
        - coefficient: 12.518595234892754
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.3296988211607332
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1.9517831911268866
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -74.57292269419797
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -47.115764956668585
          powers: {alpha: 3, elevator: 1}
        - coefficient: -5.541358436832837
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.88650819758436
          powers: {beta: 2, elevator: 1}
      - - coefficient: 4.439207254458952
          powers: {beta: 2, elevator: 1}
        - coefficient: -18.123225683184593
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 34.59860503777328
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.3919784484055975
          powers: {alpha: 1, elevator: 1}
        - coefficient: 19.359809177955768
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -1.5595823291606254
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.37030664735726726
          powers: {elevator: 1}
        - coefficient: -183.5949528732215
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -10.04989896613326
          powers: {beta: 4, elevator: 1}
        - coefficient: 311.6624381056443
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -12.12904845899878
          powers: {beta: 2, elevator: 1}
        - coefficient: -49.13633373638813
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -5.98372473003412
          powers: {alpha: 2, elevator: 1}
        - coefficient: -97.0730188633981
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 3.9231862508459403
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.4536227863932698
          powers: {beta: 5, elevator: 1}
        - coefficient: 131.43141623803598
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 2411.125327926333
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 11.028863014983653
          powers: {beta: 4, elevator: 1}
        - coefficient: -5216.184785225047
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_elevator+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -1.7648259557349264
          powers: {elevator: 1}
        - coefficient: 0.6881655706859271
          powers: {beta: 2, elevator: 1}
        - coefficient: 138.50146451059697
          powers: {alpha: 3, elevator: 1}
        - coefficient: -55.784484144591445
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -30.579163309094664
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 21.84259530707305
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.5980964231419903
          powers: {beta: 6, elevator: 1}
      - - coefficient: -1.7315206960943337
          powers: {elevator: 1}
        - coefficient: 2.327570158350004
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.1110580456336407
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.43597725382874397
          powers: {beta: 3, elevator: 1}
        - coefficient: -1.780869270504434
          powers: {beta: 4, elevator: 1}
        - coefficient: -23.761110157458184
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 11.816059596234252
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -28.076812658139705
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -169.51131287799004
          powers: {alpha: 3, elevator: 1}
        - coefficient: -19.386797308857258
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.617281130775306
          powers: {elevator: 1}
        - coefficient: 2.830487701226452
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.07143343528566584
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.687782506076701
          powers: {beta: 4, elevator: 1}
        - coefficient: -8.566574172233697
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 5.187926527830624
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 30.654288705737176
          powers: {alpha: 2, elevator: 1}
        - coefficient: -83.52513452613108
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1121.806069857845
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -1.3948447362454564
          powers: {elevator: 1}
        - coefficient: 3.0055996954746944
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.788736276591474
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.2631795907978356
          powers: {beta: 4, elevator: 1}
        - coefficient: -493.83390000881855
          powers: {alpha: 3, elevator: 1}
        - coefficient: -5807.436448234597
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -152.04881230354135
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -3.2396587926599048
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 25.648810205781682
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.4356747636533079
          powers: {beta: 5, elevator: 1}
      - - coefficient: -1.0966802708408359
          powers: {elevator: 1}
        - coefficient: 1.7506382516771215
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.7172848243058514
          powers: {alpha: 1, elevator: 1}
        - coefficient: -12.52628511022102
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 11.511000161613236
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 5.926555064239752
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 38.474797313825995
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.033215232128830284
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.07507432521955887
          powers: {beta: 3, elevator: 1}
        - coefficient: -234.52900614866329
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.7264616629619574
          powers: {elevator: 1}
        - coefficient: 0.5527486864169706
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.8057322919959008
          powers: {alpha: 1, elevator: 1}
        - coefficient: 117.97104542981322
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.4829497392493638
          powers: {beta: 5, elevator: 1}
        - coefficient: 3.809621193366557
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 1.4034266744879174
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.5923341527536075
          powers: {alpha: 2, elevator: 1}
        - coefficient: 88.37546694234545
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.4471644672468293
          powers: {elevator: 1}
        - coefficient: 1.6282014836757381
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.3002803147331925
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.0021258893235176
          powers: {beta: 5, elevator: 1}
        - coefficient: -6.911543773014666
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -8.88629317474043
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.2486054037848249
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -0.34640934971391346
          powers: {elevator: 1}
        - coefficient: 0.48890873101250043
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.3774450948245043
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.002445537644675486
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.7857079239012734
          powers: {alpha: 2, elevator: 1}
        - coefficient: 14.484695443953163
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -4.7757337874260495
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.3585326525360325
          powers: {elevator: 1}
        - coefficient: 0.14689039676019158
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.5751858378880046
          powers: {beta: 5, elevator: 1}
        - coefficient: 5.3334902107238
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.0832476176956192
          powers: {beta: 2, elevator: 1}
        - coefficient: -79.24597875921803
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -22.3496368660147
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 14.612014894221407
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.7887677578382807
          powers: {beta: 4, elevator: 1}
        - coefficient: -27.061322245927826
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 6.342280959207227
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.7817116636170377
          powers: {beta: 3, elevator: 1}
        - coefficient: 1.5710133796301897
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.9225802436487727
          powers: {beta: 4, elevator: 1}
        - coefficient: 73.43877741024086
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.32894114585990536
          powers: {elevator: 1}
        - coefficient: -0.0026926251283443964
          powers: {beta: 1, elevator: 1}
        - coefficient: -61.77836492417373
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 23.996031488414687
          powers: {alpha: 2, elevator: 1}
        - coefficient: -20.112679058525114
          powers: {alpha: 1, beta: 4, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        elevator: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 31.973113914893958
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.3970048613624658
          powers: {beta: 5, aileron: 1}
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: -2.7693684341407834
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -95.94811737186728
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 200.30176555043465
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -317.7199010258315
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1.8485935570248315
          powers: {beta: 1, aileron: 1}
        - coefficient: -47.893267386226476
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.23359642495260743
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.32596936423148065
          powers: {aileron: 1}
        - coefficient: 8.428183824656895
          powers: {beta: 4, aileron: 1}
        - coefficient: -1440.4506538723394
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -46.0881643070921
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 3.449150461266632
          powers: {beta: 2, aileron: 1}
        - coefficient: 712.8132710611059
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -70.19073221613915
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 120.2289567320504
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.2799639505584543
          powers: {aileron: 1}
        - coefficient: 4.018995211936041
          powers: {beta: 4, aileron: 1}
        - coefficient: 156.17426819459735
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 3807.0851181299217
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -1.0868233697715692
          powers: {beta: 2, aileron: 1}
        - coefficient: -775.9763438262556
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -87.43628671933546
          powers: {alpha: 3, aileron: 1}
        - coefficient: -12.318683741501
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.15015902034955692
          powers: {aileron: 1}
        - coefficient: -6350.112755134717
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -2.023083513986875
          powers: {beta: 2, aileron: 1}
        - coefficient: 3.0487175734194425
          powers: {beta: 4, aileron: 1}
        - coefficient: 2.2844253958842993
          powers: {alpha: 1, aileron: 1}
        - coefficient: -9.244407358291777
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 72.89221799876012
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 2.6244959252023876
          powers: {alpha: 2, aileron: 1}
        - coefficient: -309.0519118774343
          powers: {alpha: 3, aileron: 1}
        - coefficient: -21.994313998441744
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.17506687556324743
          powers: {aileron: 1}
        - coefficient: 17.778133576899474
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 4.1061363258392225
          powers: {beta: 4, aileron: 1}
        - coefficient: -1.9895226489509672
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.2551361109532544
          powers: {alpha: 1, aileron: 1}
        - coefficient: 275.9481997235388
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1860.751708340461
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 3.91516573702206
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 14.327092415397711
          powers: {alpha: 2, aileron: 1}
        - coefficient: -39.16266045262293
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.266836289393623
          powers: {aileron: 1}
        - coefficient: -138.9421982204516
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.7184721996492075
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.8728569002020943
          powers: {beta: 4, aileron: 1}
        - coefficient: -86.20157545607022
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -12.704739610050117
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 1.6685631248211212
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -39.449881678486015
          powers: {alpha: 2, aileron: 1}
        - coefficient: 36.40483232280931
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.30550278089131344
          powers: {aileron: 1}
        - coefficient: -623.2541850575795
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.9240398796098263
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 6.1645822399511365
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1.2283125332726006
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.3738617143470366
          powers: {beta: 2, aileron: 1}
        - coefficient: 1533.9239479519988
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -3409.076438232963
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 4.502665931479731
          powers: {beta: 4, aileron: 1}
        - coefficient: -3.708956725119762
          powers: {beta: 6, aileron: 1}
      - - coefficient: -0.4448487306324286
          powers: {aileron: 1}
        - coefficient: -8.02090766416469
          powers: {alpha: 1, aileron: 1}
        - coefficient: 151.16491173841496
          powers: {alpha: 3, aileron: 1}
        - coefficient: 22.253361178661613
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.6899063878571097
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.9485266012698257
          powers: {beta: 4, aileron: 1}
        - coefficient: 5610.585608588314
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 68.31272075743078
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -113.95781662673268
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -3862.925215321771
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -0.9079811303263511
          powers: {aileron: 1}
        - coefficient: -331.9895387383734
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 195.35226530206901
          powers: {alpha: 3, aileron: 1}
        - coefficient: 223.9948262590424
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -12.374080653743373
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -11.004283829297508
          powers: {beta: 6, aileron: 1}
        - coefficient: 2.8195411778867125
          powers: {beta: 2, aileron: 1}
        - coefficient: 195.7440527196416
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -4.17668438460364
          powers: {alpha: 2, aileron: 1}
        - coefficient: 12.268883070764943
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 94.79100736853741
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 23.494340500972445
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.8914021576244501
          powers: {aileron: 1}
        - coefficient: 144.42094998848924
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -131.42798328174607
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 351.70603083488635
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -8.411626935582609
          powers: {beta: 2, aileron: 1}
      - - coefficient: -1225.5563107853027
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -3.756147532115976
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1621.1114737857363
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -1.2156017124025444
          powers: {aileron: 1}
        - coefficient: 95.80101417902668
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 15.774051196258917
          powers: {beta: 2, aileron: 1}
        - coefficient: -354.7070914593135
          powers: {alpha: 1, beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.23359642495260743
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.32596936423148065
          powers: {aileron: 1}
        - coefficient: -8.428183824656895
          powers: {beta: 4, aileron: 1}
        - coefficient: 1440.4506538723394
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 46.0881643070921
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.449150461266632
          powers: {beta: 2, aileron: 1}
        - coefficient: -712.8132710611059
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 70.19073221613915
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -120.2289567320504
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.2799639505584543
          powers: {aileron: 1}
        - coefficient: -4.018995211936041
          powers: {beta: 4, aileron: 1}
        - coefficient: -156.17426819459735
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -3807.0851181299217
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 1.0868233697715692
          powers: {beta: 2, aileron: 1}
        - coefficient: 775.9763438262556
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 87.43628671933546
          powers: {alpha: 3, aileron: 1}
        - coefficient: 12.318683741501
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.15015902034955692
          powers: {aileron: 1}
        - coefficient: 6350.112755134717
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 2.023083513986875
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.0487175734194425
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.2844253958842993
          powers: {alpha: 1, aileron: 1}
        - coefficient: 9.244407358291777
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -72.89221799876012
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -2.6244959252023876
          powers: {alpha: 2, aileron: 1}
        - coefficient: 309.0519118774343
          powers: {alpha: 3, aileron: 1}
        - coefficient: 21.994313998441744
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.17506687556324743
          powers: {aileron: 1}
        - coefficient: -17.778133576899474
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -4.1061363258392225
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.9895226489509672
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.2551361109532544
          powers: {alpha: 1, aileron: 1}
        - coefficient: -275.9481997235388
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1860.751708340461
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -3.91516573702206
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -14.327092415397711
          powers: {alpha: 2, aileron: 1}
        - coefficient: 39.16266045262293
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.266836289393623
          powers: {aileron: 1}
        - coefficient: 138.9421982204516
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.7184721996492075
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.8728569002020943
          powers: {beta: 4, aileron: 1}
        - coefficient: 86.20157545607022
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 12.704739610050117
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -1.6685631248211212
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 39.449881678486015
          powers: {alpha: 2, aileron: 1}
        - coefficient: -36.40483232280931
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.30550278089131344
          powers: {aileron: 1}
        - coefficient: 623.2541850575795
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.9240398796098263
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -6.1645822399511365
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1.2283125332726006
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.3738617143470366
          powers: {beta: 2, aileron: 1}
        - coefficient: -1533.9239479519988
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 3409.076438232963
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -4.502665931479731
          powers: {beta: 4, aileron: 1}
        - coefficient: 3.708956725119762
          powers: {beta: 6, aileron: 1}
      - - coefficient: 0.4448487306324286
          powers: {aileron: 1}
        - coefficient: 8.02090766416469
          powers: {alpha: 1, aileron: 1}
        - coefficient: -151.16491173841496
          powers: {alpha: 3, aileron: 1}
        - coefficient: -22.253361178661613
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.6899063878571097
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.9485266012698257
          powers: {beta: 4, aileron: 1}
        - coefficient: -5610.585608588314
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -68.31272075743078
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 113.95781662673268
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 3862.925215321771
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 0.9079811303263511
          powers: {aileron: 1}
        - coefficient: 331.9895387383734
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -195.35226530206901
          powers: {alpha: 3, aileron: 1}
        - coefficient: -223.9948262590424
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 12.374080653743373
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 11.004283829297508
          powers: {beta: 6, aileron: 1}
        - coefficient: -2.8195411778867125
          powers: {beta: 2, aileron: 1}
        - coefficient: -195.7440527196416
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 4.17668438460364
          powers: {alpha: 2, aileron: 1}
        - coefficient: -12.268883070764943
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -94.79100736853741
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -23.494340500972445
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.8914021576244501
          powers: {aileron: 1}
        - coefficient: -144.42094998848924
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 131.42798328174607
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -351.70603083488635
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 8.411626935582609
          powers: {beta: 2, aileron: 1}
      - - coefficient: 1225.5563107853027
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 3.756147532115976
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1621.1114737857363
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 1.2156017124025444
          powers: {aileron: 1}
        - coefficient: -95.80101417902668
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -15.774051196258917
          powers: {beta: 2, aileron: 1}
        - coefficient: 354.7070914593135
          powers: {alpha: 1, beta: 6, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - - coefficient: 0.06127213894607619
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.5730517421531253
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -0.5181490484990264
          powers: {alpha: 1, beta: 1, aileron: 1}
      - []
      - []
      - []
      - - coefficient: 2.497566732685838
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 21.807116690419207
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 38.05184069930512
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1.454481859508996
          powers: {beta: 1, aileron: 1}
        - coefficient: 32.207115680717834
          powers: {alpha: 1, beta: 3, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 367.5975721737622
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -2.9897688236022364
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.2771697002603588
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.11680883628785656
          powers: {aileron: 1}
        - coefficient: 49.912453140640324
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -8.130089590661587
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 14.72771369482464
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.07874892489430686
          powers: {aileron: 1}
        - coefficient: 254.25891699780027
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.8891047112078097
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.4925001645692325
          powers: {alpha: 1, aileron: 1}
        - coefficient: -15.423621514779649
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.6987435002474683
          powers: {beta: 2, aileron: 1}
        - coefficient: -944.4638879025676
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.7488037871054004
          powers: {beta: 2, aileron: 1}
        - coefficient: -61.643511117103614
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -3069.738269336913
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 99.88274714892457
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.111942988915812
          powers: {alpha: 1, aileron: 1}
        - coefficient: -172.18866942159866
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 8.55324144770305
          powers: {alpha: 2, aileron: 1}
        - coefficient: 446.7551677828693
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 16.294144577109176
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.05582597587546865
          powers: {aileron: 1}
        - coefficient: 0.5412465282679276
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.460142735784217
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1169.0022739353358
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -21.159220832630744
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.2047890870665607
          powers: {beta: 4, aileron: 1}
        - coefficient: 300.4931780540163
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.28536612741945483
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.10354924073863468
          powers: {aileron: 1}
        - coefficient: -11.666958887652129
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.8062316805870463
          powers: {alpha: 1, aileron: 1}
        - coefficient: 5.17755471403362
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -44.45208267647531
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.04348486850962851
          powers: {beta: 4, aileron: 1}
        - coefficient: 520.1063563028537
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 1.769913348924501
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.8728680429524753
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.514394601461987
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.05997325524797318
          powers: {aileron: 1}
        - coefficient: 142.62321040834823
          powers: {alpha: 3, aileron: 1}
        - coefficient: -160.54977314696595
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 201.8348149425655
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -3.9321402128315177
          powers: {beta: 4, aileron: 1}
        - coefficient: 25.237197543019253
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.7488305957690276
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 1.8045770538801182
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.12546391245027094
          powers: {aileron: 1}
        - coefficient: -10.692964404598827
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.3650264067437636
          powers: {beta: 2, aileron: 1}
        - coefficient: 814.6000942274562
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 54.7903360558621
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -33.88621498635704
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 3.302190262669128
          powers: {alpha: 1, aileron: 1}
        - coefficient: -67.99316616451364
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1261.5688693357874
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -685.1217993360829
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.651421928170869
          powers: {alpha: 1, aileron: 1}
        - coefficient: -440.552530932615
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 68.92636497208856
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.0019046964687361118
          powers: {aileron: 1}
        - coefficient: 169.21995386926847
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.9136481308124056
          powers: {beta: 6, aileron: 1}
        - coefficient: 5.26751293137724
          powers: {alpha: 2, aileron: 1}
        - coefficient: -47.3539097354171
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 24.861723235688316
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -100.60984589388624
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -28.654034504234602
          powers: {beta: 4, aileron: 1}
        - coefficient: -683.8679039661362
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 14.788280170996893
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1634.3550611050546
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 1262.1295070030644
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 10.83602634830113
          powers: {beta: 2, aileron: 1}
        - coefficient: 3.0152286844067664
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 897.2187372865826
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 335.6385004296916
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -179.95064668392683
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.5755842999123864
          powers: {aileron: 1}
        - coefficient: -16.222324554112003
          powers: {beta: 2, aileron: 1}
        - coefficient: 5.740080305004189
          powers: {alpha: 1, aileron: 1}
        - coefficient: 313.5632414707626
          powers: {alpha: 1, beta: 4, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cm_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -367.5975721737622
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 2.9897688236022364
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.2771697002603588
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.11680883628785656
          powers: {aileron: 1}
        - coefficient: -49.912453140640324
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 8.130089590661587
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -14.72771369482464
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.07874892489430686
          powers: {aileron: 1}
        - coefficient: -254.25891699780027
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.8891047112078097
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.4925001645692325
          powers: {alpha: 1, aileron: 1}
        - coefficient: 15.423621514779649
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.6987435002474683
          powers: {beta: 2, aileron: 1}
        - coefficient: 944.4638879025676
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.7488037871054004
          powers: {beta: 2, aileron: 1}
        - coefficient: 61.643511117103614
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 3069.738269336913
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -99.88274714892457
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.111942988915812
          powers: {alpha: 1, aileron: 1}
        - coefficient: 172.18866942159866
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -8.55324144770305
          powers: {alpha: 2, aileron: 1}
        - coefficient: -446.7551677828693
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -16.294144577109176
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.05582597587546865
          powers: {aileron: 1}
        - coefficient: -0.5412465282679276
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.460142735784217
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1169.0022739353358
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 21.159220832630744
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.2047890870665607
          powers: {beta: 4, aileron: 1}
        - coefficient: -300.4931780540163
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.28536612741945483
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.10354924073863468
          powers: {aileron: 1}
        - coefficient: 11.666958887652129
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.8062316805870463
          powers: {alpha: 1, aileron: 1}
        - coefficient: -5.17755471403362
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 44.45208267647531
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.04348486850962851
          powers: {beta: 4, aileron: 1}
        - coefficient: -520.1063563028537
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -1.769913348924501
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.8728680429524753
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3.514394601461987
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.05997325524797318
          powers: {aileron: 1}
        - coefficient: -142.62321040834823
          powers: {alpha: 3, aileron: 1}
        - coefficient: 160.54977314696595
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -201.8348149425655
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 3.9321402128315177
          powers: {beta: 4, aileron: 1}
        - coefficient: -25.237197543019253
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.7488305957690276
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -1.8045770538801182
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.12546391245027094
          powers: {aileron: 1}
        - coefficient: 10.692964404598827
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.3650264067437636
          powers: {beta: 2, aileron: 1}
        - coefficient: -814.6000942274562
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -54.7903360558621
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 33.88621498635704
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.302190262669128
          powers: {alpha: 1, aileron: 1}
        - coefficient: 67.99316616451364
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1261.5688693357874
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 685.1217993360829
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.651421928170869
          powers: {alpha: 1, aileron: 1}
        - coefficient: 440.552530932615
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -68.92636497208856
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.0019046964687361118
          powers: {aileron: 1}
        - coefficient: -169.21995386926847
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.9136481308124056
          powers: {beta: 6, aileron: 1}
        - coefficient: -5.26751293137724
          powers: {alpha: 2, aileron: 1}
        - coefficient: 47.3539097354171
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -24.861723235688316
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 100.60984589388624
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 28.654034504234602
          powers: {beta: 4, aileron: 1}
        - coefficient: 683.8679039661362
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -14.788280170996893
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1634.3550611050546
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -1262.1295070030644
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -10.83602634830113
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.0152286844067664
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -897.2187372865826
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -335.6385004296916
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 179.95064668392683
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.5755842999123864
          powers: {aileron: 1}
        - coefficient: 16.222324554112003
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.740080305004189
          powers: {alpha: 1, aileron: 1}
        - coefficient: -313.5632414707626
          powers: {alpha: 1, beta: 4, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, -0.016622183352326948]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: polynomial
      name: Cm_rudder+-10sat
      terms:
      - coefficient: 16.542409469960962
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 0.3457626081404454
        powers: {beta: 5, rudder: 1}
      - coefficient: -114.36646517239703
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: -26.438424123587243
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -4.082281559581248
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 255.2127321305666
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 22.7019615910984
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 8.42228597459687
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: -245.31115706979247
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -2.7793836638219833
        powers: {alpha: 1, beta: 3, rudder: 1}
      - coefficient: 101.46751010164164
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -13.624267294723486
        powers: {alpha: 2, beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_rudder+-10pos
      terms:
      - coefficient: -113.65584279472738
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: -0.14293393684175165
        powers: {rudder: 1}
      - coefficient: 25.728110988248165
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 2.731007732850593
        powers: {beta: 6, rudder: 1}
      - coefficient: -91.08429388332755
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 67.93980010708752
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -4.949612009966442
        powers: {alpha: 1, beta: 4, rudder: 1}
      - coefficient: 40.71941914923184
        powers: {alpha: 7, rudder: 1}
      - coefficient: -178.2188015545275
        powers: {alpha: 6, rudder: 1}
      - coefficient: 293.2908148926624
        powers: {alpha: 5, rudder: 1}
      - coefficient: -221.81290950175153
        powers: {alpha: 4, rudder: 1}
      - coefficient: 74.11883712593455
        powers: {alpha: 3, rudder: 1}
      - coefficient: 404.7978918003099
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -189.80029570628426
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -677.4529358787886
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 530.4826569908644
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -8.308163167209266
        powers: {alpha: 2, rudder: 1}
      - coefficient: 44.18568976839647
        powers: {alpha: 7, beta: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.007933314781792407, 0.16659961041764054]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_rudder+-10neg
      terms:
      - coefficient: 113.65584279472738
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.14293393684175165
        powers: {rudder: 1}
      - coefficient: -25.728110988248165
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -2.731007732850593
        powers: {beta: 6, rudder: 1}
      - coefficient: 91.08429388332755
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: -67.93980010708752
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: 4.949612009966442
        powers: {alpha: 1, beta: 4, rudder: 1}
      - coefficient: -40.71941914923184
        powers: {alpha: 7, rudder: 1}
      - coefficient: 178.2188015545275
        powers: {alpha: 6, rudder: 1}
      - coefficient: -293.2908148926624
        powers: {alpha: 5, rudder: 1}
      - coefficient: 221.81290950175153
        powers: {alpha: 4, rudder: 1}
      - coefficient: -74.11883712593455
        powers: {alpha: 3, rudder: 1}
      - coefficient: -404.7978918003099
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 189.80029570628426
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: 677.4529358787886
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -530.4826569908644
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 8.308163167209266
        powers: {alpha: 2, rudder: 1}
      - coefficient: -44.18568976839647
        powers: {alpha: 7, beta: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.16659961041764054, -0.007933314781792407]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_rudder+-30sat
      terms:
      - coefficient: -0.28987281739288906
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -0.4237256520350733
        powers: {beta: 3, rudder: 1}
      - coefficient: 14.360099126924316
        powers: {alpha: 4, beta: 3, rudder: 1}
      - coefficient: -20.03503637373232
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: -15.016603164339843
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: 0.5049140036466231
        powers: {alpha: 1, beta: 1, rudder: 1}
      - coefficient: 20.94805435468723
        powers: {alpha: 3, beta: 5, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_rudder+-30pos
      terms:
      - coefficient: -4.9300236092804814
        powers: {alpha: 7, rudder: 1}
      - coefficient: 2.514234938736106
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 0.14623899506796287
        powers: {rudder: 1}
      - coefficient: -37.17627099399959
        powers: {alpha: 5, rudder: 1}
      - coefficient: -1.4037773909589382
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: -6.993517607389229
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.9003945143130134
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: -2.3472263324684373
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 22.625913278498547
        powers: {alpha: 6, rudder: 1}
      - coefficient: 26.35197940084559
        powers: {alpha: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_rudder+-30neg
      terms:
      - coefficient: 4.9300236092804814
        powers: {alpha: 7, rudder: 1}
      - coefficient: -2.514234938736106
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -0.14623899506796287
        powers: {rudder: 1}
      - coefficient: 37.17627099399959
        powers: {alpha: 5, rudder: 1}
      - coefficient: 1.4037773909589382
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: 6.993517607389229
        powers: {alpha: 3, rudder: 1}
      - coefficient: -0.9003945143130134
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 2.3472263324684373
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -22.625913278498547
        powers: {alpha: 6, rudder: 1}
      - coefficient: -26.35197940084559
        powers: {alpha: 4, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      hold: rational
    - kind: blended
      name: Cm_q_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -47.851498470933066
          powers: {q_hat: 1}
        - coefficient: 31.66136263234094
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -41.65810296462843
          powers: {q_hat: 1}
        - coefficient: 40.86741365158208
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 9345.765833295793
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -783494.172780533
          powers: {q_hat: 4}
        - coefficient: -14655198.319514545
          powers: {alpha: 1, q_hat: 4}
        - coefficient: -2192.1470301839463
          powers: {q_hat: 3}
      - - coefficient: -29.057753233636053
          powers: {q_hat: 1}
        - coefficient: 4870.4443170453205
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -178297.06240199372
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -2249.9966366971043
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -175353.26082785006
          powers: {q_hat: 3}
        - coefficient: -652615226.2112237
          powers: {alpha: 3, q_hat: 3}
      - - coefficient: -43.02388542800468
          powers: {q_hat: 1}
        - coefficient: 3417.117076415888
          powers: {q_hat: 2}
        - coefficient: -171.3616367538507
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -172586.57818290745
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 9772.642594750438
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -28257.148188570198
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -52.715952851877
          powers: {q_hat: 1}
        - coefficient: 1045.6077856738007
          powers: {q_hat: 2}
        - coefficient: -23300.390229156885
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 2189.561808335942
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 1622250.752640471
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -14448.586997462546
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -42.42210413331004
          powers: {q_hat: 1}
        - coefficient: 43.382910757591596
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2741.9782427219757
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 9989.293072743858
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -522.8735603941881
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -126263.75823867827
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -35.71569770979667
          powers: {q_hat: 1}
        - coefficient: 8.799414680829937
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -15.791078322573172
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -32.554385201151
          powers: {q_hat: 1}
        - coefficient: -1.7451554413622339
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 13.661557000626766
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -32.58727478556562
          powers: {q_hat: 1}
      - - coefficient: -32.58265299367904
          powers: {q_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
      blend: compact
      hold: rational
    Cn:
    - kind: blended
      name: Cn_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.22188757287584626
          powers: {beta: 1}
        - coefficient: -0.21191852631044453
          powers: {beta: 3}
      - - coefficient: 0.21723457247356703
          powers: {beta: 1}
        - coefficient: -0.2107582222733916
          powers: {beta: 3}
        - coefficient: -0.0731895460009719
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.20228452938712801
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.42970625552155345
          powers: {alpha: 2, beta: 1}
        - coefficient: 2.103562543385292
          powers: {alpha: 2, beta: 5}
      - - coefficient: 0.1897842524074674
          powers: {beta: 1}
        - coefficient: -0.20339768740371816
          powers: {beta: 3}
        - coefficient: 0.0014301090606105577
          powers: {alpha: 1, beta: 1}
        - coefficient: -3.129244235364899
          powers: {alpha: 1, beta: 3}
        - coefficient: 8.366951350803806
          powers: {alpha: 2, beta: 1}
        - coefficient: -67.64365652194776
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.06563435060261368
          powers: {beta: 5}
        - coefficient: 55.73789450264776
          powers: {alpha: 3, beta: 1}
        - coefficient: 87.98472424881211
          powers: {alpha: 2, beta: 5}
        - coefficient: 5.195000408234223
          powers: {alpha: 1, beta: 5}
        - coefficient: 334.1398203892633
          powers: {alpha: 3, beta: 5}
        - coefficient: -297.1411874405046
          powers: {alpha: 3, beta: 3}
        - coefficient: -1.0775215663286967e-13
          powers: {alpha: 2, beta: 4}
        - coefficient: 2.122636857620238e-13
          powers: {alpha: 2, beta: 6}
      - - coefficient: 0.1013825580079816
          powers: {beta: 1}
        - coefficient: -0.23695186429695297
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.2431696145285615
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.00870522084188103
          powers: {beta: 3}
        - coefficient: 1.0258697172638858
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.037711033203119255
          powers: {alpha: 2, beta: 1}
        - coefficient: -28.218144555342736
          powers: {alpha: 2, beta: 5}
        - coefficient: 19.068334228743517
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.0019291385049260644
          powers: {beta: 5}
        - coefficient: -43.764445483077964
          powers: {alpha: 3, beta: 1}
        - coefficient: -275.4184569616351
          powers: {alpha: 3, beta: 5}
        - coefficient: 245.84597870299882
          powers: {alpha: 3, beta: 3}
        - coefficient: -2.1383829891136347e-14
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.149637222022914e-14
          powers: {alpha: 1, beta: 4}
      - - coefficient: 0.02573643996350714
          powers: {beta: 1}
        - coefficient: -0.8778770535511146
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.2786119579111782
          powers: {beta: 3}
        - coefficient: 3.324792513783297
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.2830553351666001
          powers: {beta: 5}
        - coefficient: -3.001318123783558
          powers: {alpha: 1, beta: 5}
        - coefficient: -14.266915791601285
          powers: {alpha: 2, beta: 3}
        - coefficient: -110.69724802470421
          powers: {alpha: 3, beta: 5}
        - coefficient: 20.316737487469574
          powers: {alpha: 2, beta: 5}
        - coefficient: -29.798299638310567
          powers: {alpha: 3, beta: 1}
        - coefficient: 144.3797031120518
          powers: {alpha: 3, beta: 3}
      - - coefficient: 0.3649062957182556
          powers: {beta: 3}
        - coefficient: -0.1462666935621004
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.3055315403905215
          powers: {beta: 5}
        - coefficient: -0.0338841928301281
          powers: {beta: 1}
        - coefficient: 2.765820667555528
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.3716855979853106
          powers: {alpha: 2, beta: 3}
        - coefficient: 85.11418564768944
          powers: {alpha: 3, beta: 5}
        - coefficient: -14.980973601498658
          powers: {alpha: 3, beta: 1}
        - coefficient: -8.262885292656735
          powers: {alpha: 2, beta: 5}
      - - coefficient: 0.20097751638448721
          powers: {beta: 3}
        - coefficient: -0.11136120953692923
          powers: {alpha: 1, beta: 5}
        - coefficient: 2.8170440708380906
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.016993803413071995
          powers: {beta: 1}
        - coefficient: -0.13065813217039782
          powers: {beta: 5}
        - coefficient: 49.895322048761116
          powers: {alpha: 3, beta: 3}
        - coefficient: -5.073793743005101
          powers: {alpha: 2, beta: 5}
        - coefficient: -0.004631413562746699
          powers: {alpha: 1, beta: 1}
        - coefficient: -90.32098787636326
          powers: {alpha: 3, beta: 5}
      - - coefficient: -0.2703453682796166
          powers: {beta: 5}
        - coefficient: -8.640742168559978
          powers: {alpha: 3, beta: 1}
        - coefficient: 3.840534768210237
          powers: {alpha: 3, beta: 3}
        - coefficient: -0.8758062870264213
          powers: {alpha: 2, beta: 1}
        - coefficient: -9.668501410130526
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.28864910615888356
          powers: {beta: 3}
        - coefficient: -0.20694497748730836
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.7791829438004267
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.02285069328963696
          powers: {beta: 1}
        - coefficient: 20.03804910581899
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.8303646427625686
          powers: {alpha: 1, beta: 3}
        - coefficient: 13.512061262499204
          powers: {alpha: 3, beta: 5}
        - coefficient: 1.1764472446566425e-15
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.7535963028994246e-14
          powers: {alpha: 2, beta: 6}
      - - coefficient: -59.22545636079252
          powers: {alpha: 2, beta: 5}
        - coefficient: -5.051628748487536
          powers: {alpha: 2, beta: 1}
        - coefficient: 44.85856778568472
          powers: {alpha: 2, beta: 3}
        - coefficient: -218.0957386531399
          powers: {alpha: 3, beta: 5}
        - coefficient: -1.2357394205438847
          powers: {alpha: 1, beta: 1}
        - coefficient: 3.588392382886695
          powers: {alpha: 1, beta: 3}
        - coefficient: -2.205570599212327
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.22781692212042406
          powers: {beta: 5}
        - coefficient: -0.0852874678342676
          powers: {beta: 1}
        - coefficient: 151.51923509617583
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.12033931034999949
          powers: {beta: 3}
        - coefficient: -8.280915344098158
          powers: {alpha: 3, beta: 1}
        - coefficient: 1.902351072696577e-15
          powers: {alpha: 1, beta: 4}
        - coefficient: -1.945032303735189e-15
          powers: {alpha: 2, beta: 6}
      - - coefficient: -4.159448604462149
          powers: {beta: 5}
        - coefficient: -0.6514172314605741
          powers: {beta: 1}
        - coefficient: 3.8205946577105854
          powers: {beta: 3}
        - coefficient: 5.652966667823727
          powers: {alpha: 1, beta: 3}
        - coefficient: 18.176794017776515
          powers: {alpha: 2, beta: 1}
        - coefficient: -7.576509679664357
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.5797526101109673
          powers: {alpha: 1, beta: 1}
        - coefficient: 188.00585798892993
          powers: {alpha: 2, beta: 5}
        - coefficient: -146.35815618598096
          powers: {alpha: 2, beta: 3}
        - coefficient: -532.6511237894823
          powers: {alpha: 3, beta: 3}
        - coefficient: 73.40215943667486
          powers: {alpha: 3, beta: 1}
        - coefficient: 687.4251628216659
          powers: {alpha: 3, beta: 5}
        - coefficient: 3.412261107257056e-17
          powers: {beta: 2}
        - coefficient: 1.3875207613144505e-15
          powers: {alpha: 1, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - []
      - - coefficient: -0.17009692216810257
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.02020536612347453
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.05854108637902897
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.011062319004004686
          powers: {aileron: 1}
        - coefficient: -0.21732648354532935
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.35164990001389457
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.09496498743762571
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.5066128416212543
          powers: {alpha: 1, beta: 2, aileron: 1}
      - []
      - - coefficient: -1.9474363153536067
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.15194643814429504
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -11.110103762181161
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.27137422894942065
          powers: {aileron: 1}
        - coefficient: -2.8400761532580003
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.8893801214100739
          powers: {beta: 5, aileron: 1}
        - coefficient: -2.3789469883131407
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 39.734600687701665
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -6.522869834306931
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 601.1497972124216
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 0.6568421251329156
          powers: {beta: 3, aileron: 1}
        - coefficient: 4.004729518342693
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.9585093206861346
          powers: {beta: 5, aileron: 1}
        - coefficient: -857.2232565975796
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -3.008020590776898
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 509.914668097832
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -19.78653805843559
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.4577513533899057
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.515622675762152
          powers: {beta: 5, aileron: 1}
      - - coefficient: 0.44910693764024284
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.8542295426866534
          powers: {beta: 5, aileron: 1}
        - coefficient: -13.666417223899655
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -152.24552461356015
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2.555644793637781
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.9690024902747421
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.6048735167580824
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.6645364197807935
          powers: {beta: 3, aileron: 1}
        - coefficient: -366.58513045750993
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -3406.501640678094
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -307.08079146653535
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.18511783209414606
          powers: {beta: 1, aileron: 1}
        - coefficient: -19.868450863599435
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 191.93415636262012
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2.046342801195051
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.8920360602214914
          powers: {beta: 5, aileron: 1}
        - coefficient: 2351.591352417102
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -151.70422047703744
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 76.85934426487347
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4023.430079276617
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -2.4382009611541298
          powers: {beta: 3, aileron: 1}
        - coefficient: -7022.090085582025
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -148.8377444515554
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 110.52373151782339
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 6.850263560389127
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -34.05664136086846
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 40.40597446965283
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2.3891012215903698
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.22368603827046918
          powers: {beta: 1, aileron: 1}
      - - coefficient: 5.269303664352456
          powers: {beta: 1, aileron: 1}
        - coefficient: 34.70301564112074
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -17.781507586339654
          powers: {beta: 3, aileron: 1}
        - coefficient: -43.48578240646054
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 218.22636267467706
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -43.89791884128126
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 222.2268153038211
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 19.11396080058689
          powers: {beta: 5, aileron: 1}
        - coefficient: -275.72361990651547
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -20.07376258159884
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 7.879625454760185
          powers: {beta: 1, aileron: 1}
        - coefficient: 105.8644474465999
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -6.097267697734921
          powers: {beta: 5, aileron: 1}
        - coefficient: -351.8450636653405
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4729.882312164284
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -43.06714295172509
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1791.820517627205
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1111.2448742552876
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -2111.0435850961153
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.8893801214100739
          powers: {beta: 5, aileron: 1}
        - coefficient: 2.3789469883131407
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -39.734600687701665
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 6.522869834306931
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -601.1497972124216
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -0.6568421251329156
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.004729518342693
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.9585093206861346
          powers: {beta: 5, aileron: 1}
        - coefficient: 857.2232565975796
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 3.008020590776898
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -509.914668097832
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 19.78653805843559
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.4577513533899057
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.515622675762152
          powers: {beta: 5, aileron: 1}
      - - coefficient: -0.44910693764024284
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.8542295426866534
          powers: {beta: 5, aileron: 1}
        - coefficient: 13.666417223899655
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 152.24552461356015
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2.555644793637781
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.9690024902747421
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.6048735167580824
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.6645364197807935
          powers: {beta: 3, aileron: 1}
        - coefficient: 366.58513045750993
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 3406.501640678094
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 307.08079146653535
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.18511783209414606
          powers: {beta: 1, aileron: 1}
        - coefficient: 19.868450863599435
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -191.93415636262012
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2.046342801195051
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.8920360602214914
          powers: {beta: 5, aileron: 1}
        - coefficient: -2351.591352417102
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 151.70422047703744
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -76.85934426487347
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4023.430079276617
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 2.4382009611541298
          powers: {beta: 3, aileron: 1}
        - coefficient: 7022.090085582025
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 148.8377444515554
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -110.52373151782339
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -6.850263560389127
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 34.05664136086846
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -40.40597446965283
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2.3891012215903698
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.22368603827046918
          powers: {beta: 1, aileron: 1}
      - - coefficient: -5.269303664352456
          powers: {beta: 1, aileron: 1}
        - coefficient: -34.70301564112074
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 17.781507586339654
          powers: {beta: 3, aileron: 1}
        - coefficient: 43.48578240646054
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -218.22636267467706
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 43.89791884128126
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -222.2268153038211
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -19.11396080058689
          powers: {beta: 5, aileron: 1}
        - coefficient: 275.72361990651547
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 20.07376258159884
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -7.879625454760185
          powers: {beta: 1, aileron: 1}
        - coefficient: -105.8644474465999
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 6.097267697734921
          powers: {beta: 5, aileron: 1}
        - coefficient: 351.8450636653405
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4729.882312164284
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 43.06714295172509
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1791.820517627205
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1111.2448742552876
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2111.0435850961153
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - - coefficient: 5.389241985189638
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.029693531906188852
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.24056566541929927
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.06329529465146631
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.09123958295416555
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.08723428230580091
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.13487018513392615
          powers: {beta: 4, aileron: 1}
      - - coefficient: 15.851499225423428
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.004769046591181353
          powers: {aileron: 1}
        - coefficient: -1.866023089826692
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.012285475306187519
          powers: {alpha: 1, aileron: 1}
        - coefficient: 6.911384225529762
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -7.068783327259325
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: -0.02296699255449628
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.004853677684608014
          powers: {aileron: 1}
      - - coefficient: 2.184271766011222
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.11885090621581891
          powers: {aileron: 1}
        - coefficient: 0.6612043336961142
          powers: {alpha: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 3.6200818598476925
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.20445542911793801
          powers: {beta: 5, aileron: 1}
      - - coefficient: 6.3570638369708545
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -3.003579107033076
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.15650667835623042
          powers: {beta: 5, aileron: 1}
        - coefficient: -20.879439586435176
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -2.485173293942698
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.6193117876824452
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.3128720618791461
          powers: {beta: 3, aileron: 1}
        - coefficient: -409.91723255642046
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 5.743773211047498
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 10.899905229119947
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.29764031146745334
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 9.714242409571753
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 0.18265148083819951
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.333096758166859
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.22712943818025413
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.0282466271359485
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3.8392337782097927
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.3993161266122815
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.28192278525652026
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.9569697186927544
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 57.02081283942182
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -3.3713473682728003
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3.6635909882941107
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.008611254390966843
          powers: {beta: 1, aileron: 1}
      - - coefficient: 92.09011838091811
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 15.66122317281322
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.30608971506892063
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.7484451262230495
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -256.95971157292473
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 387.5716201151234
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.011552124666632201
          powers: {beta: 1, aileron: 1}
        - coefficient: -3.210063420863315
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2761.9173605354026
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 4860.839318119311
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -1.5450428819685587
          powers: {beta: 1, aileron: 1}
        - coefficient: -15.03734173195711
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -8.486184824081434
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 494.9479441591239
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2828.0801848442165
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 3095.3286471913384
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 14.601940579885284
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 116.88476304061443
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -278.7917691036438
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 4.562796810987652
          powers: {beta: 3, aileron: 1}
        - coefficient: -6.026642732659283
          powers: {beta: 5, aileron: 1}
      - - coefficient: 1.0381961419989711
          powers: {beta: 1, aileron: 1}
        - coefficient: 35.757209874293984
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 62.86298637782174
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 434.664353107677
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -170.59046403736977
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -28.690244511874127
          powers: {beta: 3, aileron: 1}
        - coefficient: 91.13511966522938
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 35.275411348433224
          powers: {beta: 5, aileron: 1}
        - coefficient: 180.06815613180655
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -534.5811187215024
          powers: {alpha: 3, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [0.016622183352326948, 0.3490658503988659]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -3.6200818598476925
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.20445542911793801
          powers: {beta: 5, aileron: 1}
      - - coefficient: -6.3570638369708545
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 3.003579107033076
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.15650667835623042
          powers: {beta: 5, aileron: 1}
        - coefficient: 20.879439586435176
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 2.485173293942698
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.6193117876824452
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.3128720618791461
          powers: {beta: 3, aileron: 1}
        - coefficient: 409.91723255642046
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -5.743773211047498
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -10.899905229119947
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.29764031146745334
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -9.714242409571753
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -0.18265148083819951
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.333096758166859
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.22712943818025413
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.0282466271359485
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -3.8392337782097927
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.3993161266122815
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.28192278525652026
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.9569697186927544
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -57.02081283942182
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 3.3713473682728003
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3.6635909882941107
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.008611254390966843
          powers: {beta: 1, aileron: 1}
      - - coefficient: -92.09011838091811
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -15.66122317281322
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.30608971506892063
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.7484451262230495
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 256.95971157292473
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -387.5716201151234
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.011552124666632201
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.210063420863315
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2761.9173605354026
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -4860.839318119311
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 1.5450428819685587
          powers: {beta: 1, aileron: 1}
        - coefficient: 15.03734173195711
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 8.486184824081434
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -494.9479441591239
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2828.0801848442165
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -3095.3286471913384
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -14.601940579885284
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -116.88476304061443
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 278.7917691036438
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -4.562796810987652
          powers: {beta: 3, aileron: 1}
        - coefficient: 6.026642732659283
          powers: {beta: 5, aileron: 1}
      - - coefficient: -1.0381961419989711
          powers: {beta: 1, aileron: 1}
        - coefficient: -35.757209874293984
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -62.86298637782174
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -434.664353107677
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 170.59046403736977
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 28.690244511874127
          powers: {beta: 3, aileron: 1}
        - coefficient: -91.13511966522938
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -35.275411348433224
          powers: {beta: 5, aileron: 1}
        - coefficient: -180.06815613180655
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 534.5811187215024
          powers: {alpha: 3, beta: 5, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        aileron: [-0.3490658503988659, -0.016622183352326948]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.06772811219702833
          powers: {rudder: 1}
        - coefficient: 0.37243488662324137
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.4226929712276326
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.06120852558240375
          powers: {rudder: 1}
        - coefficient: 0.3112339926020704
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.342288391217855
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.05116164826165205
          powers: {rudder: 1}
        - coefficient: 0.257536164667057
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.30456999065214574
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.022095973840167874
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.04038467369977009
          powers: {rudder: 1}
        - coefficient: 0.12792698930907986
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.13989568852549594
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.15011251837365183
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.5549657506366804
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.029753854497981055
          powers: {rudder: 1}
        - coefficient: 0.03298381459411348
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.020555237392417616
          powers: {rudder: 1}
        - coefficient: 0.09717794167707032
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.011988947258795683
          powers: {rudder: 1}
        - coefficient: 12.185012661800211
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.9336526746366283
          powers: {alpha: 1, beta: 6, rudder: 1}
      - - coefficient: -1.332468083512811
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.001092328809771318
          powers: {beta: 2, rudder: 1}
        - coefficient: 87.14659480758067
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -62.31330539826575
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 0.16936651772802638
          powers: {alpha: 1, rudder: 1}
        - coefficient: -46.448110816735685
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -0.338986869022076
          powers: {beta: 6, rudder: 1}
        - coefficient: 22.809675231808697
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 60.148348876144325
          powers: {alpha: 3, rudder: 1}
        - coefficient: 9.203904999242337
          powers: {alpha: 2, rudder: 1}
        - coefficient: -48.73236367866206
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -90.2191121693561
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.025499116154231477
          powers: {rudder: 1}
        - coefficient: -345.8755110434001
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 0.018344032772276017
          powers: {beta: 6, rudder: 1}
        - coefficient: -0.3530370905446817
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 1.1242253392018051
          powers: {rudder: 1}
        - coefficient: 6.941651074794226
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.8513019324428852
          powers: {alpha: 2, rudder: 1}
        - coefficient: -3.6623968452891873
          powers: {beta: 2, rudder: 1}
        - coefficient: -14.34946745314006
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 92.88998196456345
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 1.3291874520963776
          powers: {beta: 4, rudder: 1}
        - coefficient: 57.32317015385465
          powers: {alpha: 3, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.15866629563584814, 0.15866629563584814]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.17654763234723653
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.17817152336993688
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.20442470015456785
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.19463736413959334
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.17917331450872942
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.20534549397432644
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.5341113346110471
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.2602176858246301
          powers: {beta: 3, rudder: 1}
        - coefficient: -9.278741843331613
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: 7.1665164039997755
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 2.5159453046676497
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -9.813973685970359
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.10917132313144412
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.3812690281261833
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.541158867836792
          powers: {beta: 5, rudder: 1}
        - coefficient: -19.842648240219567
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -1.2489837024160126
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 2.7629512474925346
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -75.4142920769722
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 354.48921979499096
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -451.8437304513621
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: 167.80813835943968
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 5.287267239352322
          powers: {beta: 5, rudder: 1}
        - coefficient: 178.99261673952716
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 1.450044171208896
          powers: {beta: 1, rudder: 1}
        - coefficient: -25.099153594181214
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -172.20329512372808
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -6.389325439059678
          powers: {beta: 3, rudder: 1}
        - coefficient: -22.24187755885573
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -0.0589928029905487
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -234.60948096577073
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -1.2923533425249558
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 11.524793631937515
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -577.7281595013437
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -6.132835126290306
          powers: {beta: 1, rudder: 1}
        - coefficient: -4682.631445863228
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 40.832740207983825
          powers: {beta: 3, rudder: 1}
        - coefficient: -86.28467538945505
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 3322.217521016043
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -49.6095659794183
          powers: {beta: 5, rudder: 1}
        - coefficient: 507.53393588958465
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -498.0368456748859
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -1973.372404240002
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -292.7769326849543
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 1671.8954541592339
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.17654763234723653
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.17817152336993688
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.20442470015456785
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.19463736413959334
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.17917331450872942
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.20534549397432644
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.5341113346110471
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.2602176858246301
          powers: {beta: 3, rudder: 1}
        - coefficient: 9.278741843331613
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -7.1665164039997755
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -2.5159453046676497
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 9.813973685970359
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.10917132313144412
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.3812690281261833
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.541158867836792
          powers: {beta: 5, rudder: 1}
        - coefficient: 19.842648240219567
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 1.2489837024160126
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -2.7629512474925346
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 75.4142920769722
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -354.48921979499096
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 451.8437304513621
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: -167.80813835943968
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -5.287267239352322
          powers: {beta: 5, rudder: 1}
        - coefficient: -178.99261673952716
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -1.450044171208896
          powers: {beta: 1, rudder: 1}
        - coefficient: 25.099153594181214
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 172.20329512372808
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 6.389325439059678
          powers: {beta: 3, rudder: 1}
        - coefficient: 22.24187755885573
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 0.0589928029905487
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 234.60948096577073
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 1.2923533425249558
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -11.524793631937515
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 577.7281595013437
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 6.132835126290306
          powers: {beta: 1, rudder: 1}
        - coefficient: 4682.631445863228
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -40.832740207983825
          powers: {beta: 3, rudder: 1}
        - coefficient: 86.28467538945505
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -3322.217521016043
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 49.6095659794183
          powers: {beta: 5, rudder: 1}
        - coefficient: -507.53393588958465
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 498.0368456748859
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 1973.372404240002
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 292.7769326849543
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1671.8954541592339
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.10553270555060841
          powers: {rudder: 1}
        - coefficient: 0.0962776502398845
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.10832787695808432
          powers: {rudder: 1}
        - coefficient: 0.09837476632238429
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.029527982739740444
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.11278022864383651
          powers: {rudder: 1}
        - coefficient: 0.14508004411813435
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.0407700953992325
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.6113500783278834
          powers: {alpha: 2, rudder: 1}
        - coefficient: -4.605832790746494
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.0779546038011395
          powers: {beta: 4, rudder: 1}
        - coefficient: 11.818434655738256
          powers: {alpha: 3, rudder: 1}
        - coefficient: -47.20190098719489
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -0.09356766359234632
          powers: {rudder: 1}
        - coefficient: 0.3619672185984707
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.06447411131392311
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.8989056898899075
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1.9705614621947405
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.5128752312761607
          powers: {alpha: 2, rudder: 1}
        - coefficient: -17.057730972438446
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.16008163959820687
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -1.4381837315117587
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: -0.058792388536932604
          powers: {rudder: 1}
        - coefficient: 0.19109210520600017
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.3297251344105443
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.06891201525345042
          powers: {alpha: 2, rudder: 1}
        - coefficient: -21.492008784402348
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.11858517552989818
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.20797100418014253
          powers: {beta: 4, rudder: 1}
        - coefficient: 15.992465974526548
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: -0.043837986306523316
          powers: {rudder: 1}
        - coefficient: 0.036982175966481984
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.22878922666161
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.07284588646892744
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.12198460214917917
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.8549248236017457
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -1.357428384056082
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: -0.03937380514083747
          powers: {rudder: 1}
        - coefficient: 0.12443717637529884
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.5538158406460492
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -8.43109463575205e-05
          powers: {beta: 2, rudder: 1}
        - coefficient: 2.4517212671092667
          powers: {alpha: 2, rudder: 1}
        - coefficient: -5.912585147645178
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -19.348656211067887
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 3.5316349469420936
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -0.008721051281506917
          powers: {rudder: 1}
        - coefficient: 0.04729676716468535
          powers: {alpha: 1, rudder: 1}
        - coefficient: -139.26752469250974
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 15.215263794989552
          powers: {alpha: 3, rudder: 1}
        - coefficient: 2.6652048912906148
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -1.954868632537419
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.05402842983872822
          powers: {beta: 2, rudder: 1}
        - coefficient: 151.12293505780298
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -1.3660540706570992
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.7515975268472822
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -19.74525577367485
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -80.07502883785773
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 23.579790806072186
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 140.73319637180018
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -1.2998689649601307
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.172615548998255
          powers: {beta: 2, rudder: 1}
        - coefficient: -16.78611827862301
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.005926962757828982
          powers: {rudder: 1}
        - coefficient: -0.15077713406565596
          powers: {beta: 6, rudder: 1}
      - - coefficient: -3.0099094548434473
          powers: {beta: 2, rudder: 1}
        - coefficient: -18.390116954224503
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -25.575104297419504
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 3.6150447935223258
          powers: {beta: 4, rudder: 1}
        - coefficient: 19.830426852634204
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 12.196819774439977
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.08814850272958923
          powers: {rudder: 1}
        - coefficient: -0.2138679603771175
          powers: {alpha: 1, rudder: 1}
        - coefficient: 7.036253092801309
          powers: {alpha: 2, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.07325813478095834
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.05462341228014646
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.07471395933523936
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.03411459092771243
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.04208097954826975
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.739417177400433
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -3.4967832117609805
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.12306570983039199
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.16439297878339248
          powers: {beta: 5, rudder: 1}
        - coefficient: 3.8563480819460856
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -0.2539421262737191
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.26450912638861085
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.06518857569544086
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.27043281664177055
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.26605755336067866
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.011865801308469835
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.23182465768540642
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.021102072316514762
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.27908977128232926
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.10861587925011135
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.03556244316426304
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.252705408356833
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.044860388087153064
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.043185664892074725
          powers: {beta: 5, rudder: 1}
        - coefficient: -1.3510812333335496
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -0.23853950544492186
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 1.1724449903066536
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.05884170413606306
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.1240909759041467
          powers: {beta: 3, rudder: 1}
        - coefficient: -664.3001970114583
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 1.81121242789509
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 0.007679575157298683
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.8824777988401403
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 334.8050921328645
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -0.11807205028022617
          powers: {beta: 5, rudder: 1}
        - coefficient: -56.915756856742114
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 29.028425965661576
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -96.74073641749712
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -84.46368225547866
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -28.92154343605137
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 253.21867024878813
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 9.550037960175272
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 140.6769436990702
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -0.20466198544663264
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.509372418788505
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.6976907808907911
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -1.908007494377527
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.1885940983124835
          powers: {beta: 5, rudder: 1}
      - - coefficient: -16.22147407306612
          powers: {beta: 3, rudder: 1}
        - coefficient: 174.65225401471778
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 284.0653683520792
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 2.609928946691026
          powers: {beta: 1, rudder: 1}
        - coefficient: 30.187002642488963
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -339.80986270096236
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 18.962165076614703
          powers: {beta: 5, rudder: 1}
        - coefficient: -161.37129903169884
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 173.83667487127948
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -382.66375964798834
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 106.2692093545868
          powers: {alpha: 2, beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.07325813478095834
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.05462341228014646
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.07471395933523936
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.03411459092771243
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.04208097954826975
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.739417177400433
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 3.4967832117609805
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.12306570983039199
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.16439297878339248
          powers: {beta: 5, rudder: 1}
        - coefficient: -3.8563480819460856
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 0.2539421262737191
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.26450912638861085
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.06518857569544086
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.27043281664177055
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.26605755336067866
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.011865801308469835
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.23182465768540642
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.021102072316514762
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.27908977128232926
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.10861587925011135
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.03556244316426304
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.252705408356833
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.044860388087153064
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.043185664892074725
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.3510812333335496
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 0.23853950544492186
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -1.1724449903066536
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.05884170413606306
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.1240909759041467
          powers: {beta: 3, rudder: 1}
        - coefficient: 664.3001970114583
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -1.81121242789509
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -0.007679575157298683
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.8824777988401403
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -334.8050921328645
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 0.11807205028022617
          powers: {beta: 5, rudder: 1}
        - coefficient: 56.915756856742114
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -29.028425965661576
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: 96.74073641749712
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 84.46368225547866
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 28.92154343605137
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -253.21867024878813
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -9.550037960175272
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -140.6769436990702
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 0.20466198544663264
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.509372418788505
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.6976907808907911
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 1.908007494377527
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.1885940983124835
          powers: {beta: 5, rudder: 1}
      - - coefficient: 16.22147407306612
          powers: {beta: 3, rudder: 1}
        - coefficient: -174.65225401471778
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -284.0653683520792
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -2.609928946691026
          powers: {beta: 1, rudder: 1}
        - coefficient: -30.187002642488963
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 339.80986270096236
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -18.962165076614703
          powers: {beta: 5, rudder: 1}
        - coefficient: 161.37129903169884
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -173.83667487127948
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 382.66375964798834
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -106.2692093545868
          powers: {alpha: 2, beta: 1, rudder: 1}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        beta: [-0.7853981633974483, 0.7853981633974483]
        rudder: [-0.5235987755982988, -0.02493327502849042]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 154.42676705585498
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -0.039510695912668405
          powers: {p_hat: 1}
        - coefficient: -20.473587556168578
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -100.05260986866439
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -0.5998986098164512
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -4.957467112012103
          powers: {p_hat: 3}
        - coefficient: -18.7137792777077
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 3525.2262569027407
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 401.0537736472937
          powers: {p_hat: 5}
        - coefficient: 4.101738287525733
          powers: {alpha: 1, p_hat: 4}
        - coefficient: 37.563789435714014
          powers: {alpha: 2, p_hat: 4}
      - - coefficient: 0.39730632370949576
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -406.98301236015493
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -24.424184350247305
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 0.07347881909355808
          powers: {p_hat: 1}
        - coefficient: -2.771910566561915
          powers: {p_hat: 3}
        - coefficient: 64508.38453215947
          powers: {alpha: 2, p_hat: 5}
        - coefficient: 153.39702145841454
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 187348.27846304345
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 6.462110237093937
          powers: {p_hat: 4}
        - coefficient: -611.6987362312904
          powers: {alpha: 2, p_hat: 4}
      - - coefficient: 0.01827527977802025
          powers: {p_hat: 1}
        - coefficient: 33.4183791916319
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 17.799824237706677
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 23955.744405565394
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 1.125766303401504
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 9.555344871188064
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 5.886294236885029
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -326104.5851076376
          powers: {alpha: 3, p_hat: 5}
        - coefficient: -90026.47748517469
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -28.13399368803621
          powers: {alpha: 1, p_hat: 4}
      - - coefficient: 1.3744549021357377
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 24487.3985351831
          powers: {p_hat: 7}
        - coefficient: -9.982386325165782
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 148.9617763980596
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -150.55316111707378
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -9076.696487039657
          powers: {alpha: 1, p_hat: 5}
        - coefficient: -87.18398239797423
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 0.3085244902992939
          powers: {p_hat: 2}
        - coefficient: 8.666281735207685
          powers: {p_hat: 3}
        - coefficient: -885.8508554611002
          powers: {p_hat: 5}
      - - coefficient: -1.8531266550129075
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 88.49931327448763
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 18.01110600357537
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 27.514763879499117
          powers: {p_hat: 3}
        - coefficient: -950290.2344375664
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 35.96222814328563
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -0.3281458670648507
          powers: {p_hat: 2}
        - coefficient: -0.06869321785635814
          powers: {p_hat: 1}
        - coefficient: -1875.6973257404522
          powers: {p_hat: 5}
        - coefficient: 182.5871024271752
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -0.19910433766423255
          powers: {p_hat: 1}
        - coefficient: 43.0954254941175
          powers: {p_hat: 3}
        - coefficient: -30.32167334960711
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -22.30927646014587
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 0.4977232611402043
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -2496.7903774005895
          powers: {p_hat: 5}
        - coefficient: 2.3796075408573083
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -92.87616770900758
          powers: {alpha: 3, p_hat: 2}
        - coefficient: -1012.230059073558
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 14408386.296471074
          powers: {alpha: 2, p_hat: 7}
      - - coefficient: -0.04810257773027253
          powers: {p_hat: 1}
        - coefficient: -100557.19572627476
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -103.55812360243011
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 4553.197503443396
          powers: {alpha: 1, p_hat: 5}
        - coefficient: 16560.75160251354
          powers: {alpha: 3, p_hat: 3}
        - coefficient: -4.87142936529247
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 620634.3051488951
          powers: {alpha: 3, p_hat: 6}
        - coefficient: 1295.938534966739
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 21.855798021182736
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -0.7888708547144657
          powers: {alpha: 1, p_hat: 1}
      - - coefficient: 0.29235018059153306
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -7.72003083662033
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 40030.13436459637
          powers: {alpha: 1, p_hat: 6}
        - coefficient: 561078.8490378204
          powers: {alpha: 2, p_hat: 6}
        - coefficient: 150.29113231005712
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 523.8863110619621
          powers: {p_hat: 5}
        - coefficient: 113.26995828210083
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 165.16087832814742
          powers: {p_hat: 6}
        - coefficient: -1287029.516160212
          powers: {alpha: 3, p_hat: 6}
        - coefficient: 12111.454809871198
          powers: {p_hat: 7}
      - - coefficient: 90.14923556751576
          powers: {p_hat: 3}
        - coefficient: -11870.93354871276
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 17886.17032043344
          powers: {p_hat: 6}
        - coefficient: -1923169.5699062888
          powers: {alpha: 2, p_hat: 6}
        - coefficient: -5917.566894224517
          powers: {p_hat: 5}
        - coefficient: -337986.4740097602
          powers: {alpha: 1, p_hat: 6}
        - coefficient: -905.4108238296
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -32831.11422297187
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 90952.35942996068
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -2896384.5609205225
          powers: {alpha: 3, p_hat: 6}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        p_hat: [-0.107, 0.107]
      scale: 1.0
      blend: compact
      hold: rational
    - kind: blended
      name: Cn_r_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.3692938249472785
          powers: {r_hat: 1}
        - coefficient: 29.324836443236467
          powers: {r_hat: 3}
        - coefficient: -83.59031094724091
          powers: {r_hat: 4}
        - coefficient: -12.055409017285031
          powers: {alpha: 1, r_hat: 3}
      - - coefficient: -0.38570436910633715
          powers: {r_hat: 1}
        - coefficient: 25.96446443232203
          powers: {r_hat: 3}
        - coefficient: -86.5702677213003
          powers: {r_hat: 4}
        - coefficient: -42.58541075452096
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 72113.64001927325
          powers: {alpha: 3, r_hat: 4}
        - coefficient: 461370.5648159609
          powers: {alpha: 2, r_hat: 6}
        - coefficient: -15.310299840577649
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -4939686.378239814
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: -0.4088038519351856
          powers: {r_hat: 1}
        - coefficient: 21.03792464175146
          powers: {r_hat: 3}
        - coefficient: -187.77601341717198
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -62.148289173462125
          powers: {r_hat: 4}
        - coefficient: 944.253932718118
          powers: {alpha: 1, r_hat: 4}
        - coefficient: 1620.282463474497
          powers: {r_hat: 6}
        - coefficient: -0.77140585289374
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -9508.589931164295
          powers: {alpha: 3, r_hat: 4}
        - coefficient: 156.82368474541136
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 10509.248024900611
          powers: {alpha: 1, r_hat: 5}
      - - coefficient: -0.4379456761439318
          powers: {r_hat: 1}
        - coefficient: 15.268651949235682
          powers: {r_hat: 3}
        - coefficient: 3.9542698442735946
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 21.218499119603973
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 83521.66891931448
          powers: {alpha: 3, r_hat: 4}
        - coefficient: -5106.0391906883015
          powers: {alpha: 2, r_hat: 4}
        - coefficient: 0.32574117231649974
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.32650112325825187
          powers: {r_hat: 1}
        - coefficient: 107.7535507375966
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 683.4812218322402
          powers: {r_hat: 5}
        - coefficient: -3990.9686240890937
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 2860.725406573603
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -427.4857830984522
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: -0.1777056977716895
          powers: {r_hat: 1}
        - coefficient: 1530.8921490024472
          powers: {r_hat: 5}
        - coefficient: -144.79264554647585
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -26.73065921713392
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 906538.9550562468
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 24388.221500108957
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 2.767351743187704
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -371.59358600744906
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -60638525.136438414
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -16.32387004098345
          powers: {r_hat: 3}
      - - coefficient: -0.39808674018439677
          powers: {r_hat: 1}
        - coefficient: 23.930321605125297
          powers: {r_hat: 3}
        - coefficient: -5.839713977132731
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -76.0323960553395
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 572.2188429512596
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 4393900.906208105
          powers: {alpha: 3, r_hat: 5}
        - coefficient: 3.024357490168695
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -0.19101565865129544
          powers: {r_hat: 2}
        - coefficient: -669676.680903783
          powers: {alpha: 1, r_hat: 7}
        - coefficient: -308044063.2840193
          powers: {alpha: 3, r_hat: 7}
      - - coefficient: -0.6822229612123729
          powers: {r_hat: 1}
        - coefficient: 120.96504510641252
          powers: {r_hat: 3}
        - coefficient: 18.678190165050836
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 415636.3911851217
          powers: {r_hat: 7}
        - coefficient: -1668586.1719461305
          powers: {alpha: 1, r_hat: 7}
        - coefficient: 2.230792703468429
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -94.75399201705659
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 79197206.39285448
          powers: {alpha: 3, r_hat: 7}
        - coefficient: -11906.208502723708
          powers: {r_hat: 5}
        - coefficient: -1955.2204903126064
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: -0.44447235623341297
          powers: {r_hat: 1}
        - coefficient: 5.370512352149684
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -35099.09499676518
          powers: {alpha: 3, r_hat: 5}
        - coefficient: 982377.5867078074
          powers: {r_hat: 7}
        - coefficient: 177.17559328964313
          powers: {r_hat: 3}
        - coefficient: -25583.689870194827
          powers: {r_hat: 5}
        - coefficient: -0.3199956067203088
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 1845.3704295879152
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 14.290249885815365
          powers: {alpha: 3, r_hat: 2}
        - coefficient: -1.9637219128949441
          powers: {alpha: 2, r_hat: 2}
      - - coefficient: -0.4319682880113699
          powers: {r_hat: 1}
        - coefficient: 938289.116843481
          powers: {r_hat: 7}
        - coefficient: 170.39335182950595
          powers: {r_hat: 3}
        - coefficient: -24572.77298733703
          powers: {r_hat: 5}
        - coefficient: -0.07995285937674551
          powers: {r_hat: 2}
        - coefficient: 15.990010573675992
          powers: {r_hat: 4}
        - coefficient: -788.2568799327937
          powers: {r_hat: 6}
        - coefficient: 395395.2538756756
          powers: {alpha: 1, r_hat: 7}
        - coefficient: -9693.795439395622
          powers: {alpha: 1, r_hat: 5}
        - coefficient: 58.73743491660756
          powers: {alpha: 1, r_hat: 3}
      validity:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 1.4835298641951802]
        r_hat: [-0.112, 0.112]
      scale: 1.0
      blend: compact
      hold: rational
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
      - coefficient: -0.003623824078472065
        powers: {}
      - coefficient: -0.15405876082908396
        powers: {alpha: 2}
      - coefficient: 15.943895018081953
        powers: {alpha: 6}
      - coefficient: 0.08263201547842178
        powers: {alpha: 3}
      - coefficient: -18.095443917958175
        powers: {alpha: 5}
      - coefficient: -0.10024201137256054
        powers: {beta: 2}
      - coefficient: 5.5410338189336
        powers: {alpha: 4}
      - coefficient: 1.0876768212309462
        powers: {beta: 4}
      - coefficient: 0.5052714400331961
        powers: {alpha: 1, beta: 2}
      - coefficient: 7.135739773762876
        powers: {alpha: 2, beta: 2}
      - coefficient: -9.137961084034396
        powers: {alpha: 1, beta: 4}
      - coefficient: -65.71362201927526
        powers: {alpha: 2, beta: 4}
      - coefficient: -0.0023810532514277984
        powers: {alpha: 1}
      - coefficient: -832.7274907011255
        powers: {alpha: 6, beta: 2}
      - coefficient: 317.9305914291685
        powers: {alpha: 3, beta: 4}
      - coefficient: 904.1774121649289
        powers: {alpha: 5, beta: 2}
      - coefficient: -258.95195126640215
        powers: {alpha: 4, beta: 2}
      - coefficient: 1299.168486678214
        powers: {alpha: 4, beta: 4}
      - coefficient: 6774.472787524674
        powers: {alpha: 6, beta: 4}
      - coefficient: -6621.134144420504
        powers: {alpha: 5, beta: 4}
      - coefficient: -8.00255361378461
        powers: {alpha: 3, beta: 2}
      - coefficient: 1.937311014425769e-13
        powers: {alpha: 6, beta: 1}
      - coefficient: -1.2325045288185334e-11
        powers: {alpha: 4, beta: 3}
      - coefficient: -3.579428907227338e-14
        powers: {alpha: 1, beta: 3}
      - coefficient: 1.1013859485857719e-12
        powers: {alpha: 3, beta: 3}
      - coefficient: -2.7040419706883417e-11
        powers: {alpha: 6, beta: 3}
      - coefficient: 3.2694385745358753e-11
        powers: {alpha: 5, beta: 3}
      - coefficient: 2.293865569286063e-13
        powers: {alpha: 2, beta: 3}
      - coefficient: -2.1946447427155376e-13
        powers: {alpha: 5, beta: 1}
      - coefficient: 5.5301030424097794e-14
        powers: {alpha: 4, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CX_damage_rudder_1
      terms:
      - coefficient: 0.08158360565937281
        powers: {rudder: 2}
      - coefficient: -1.1325805943887046
        powers: {alpha: 2, rudder: 2}
      - coefficient: -0.05514663606610444
        powers: {beta: 1, rudder: 1}
      - coefficient: -4.90969038101286
        powers: {alpha: 2, beta: 1, rudder: 3}
      - coefficient: -26.982087458770337
        powers: {alpha: 6, rudder: 2}
      - coefficient: 13.201215840203917
        powers: {alpha: 3, rudder: 2}
      - coefficient: 463.9300911281428
        powers: {alpha: 6, beta: 1, rudder: 3}
      - coefficient: 0.7424667280763816
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: -190.7561296751641
        powers: {alpha: 6, rudder: 4}
      - coefficient: -0.15076988919153472
        powers: {alpha: 1, rudder: 2}
      - coefficient: 0.3793497677624291
        powers: {alpha: 1, rudder: 4}
      - coefficient: -0.0612232569173006
        powers: {rudder: 4}
      - coefficient: -8.862594183575748
        powers: {alpha: 3, beta: 2, rudder: 2}
      - coefficient: 163.58199368055833
        powers: {alpha: 5, rudder: 4}
      - coefficient: -29.543372152532616
        powers: {alpha: 3, rudder: 4}
      - coefficient: -1.3652100217709173
        powers: {alpha: 1, beta: 3, rudder: 3}
      - coefficient: 5.805719294078494
        powers: {alpha: 5, beta: 2, rudder: 2}
      - coefficient: 23.453797532503557
        powers: {alpha: 4, beta: 2, rudder: 4}
      - coefficient: -45.67516777367944
        powers: {alpha: 4, rudder: 2}
      - coefficient: 5.500820482701689
        powers: {alpha: 2, rudder: 4}
      - coefficient: 79.47727987301116
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 0.07444532133364062
        powers: {beta: 1, rudder: 3}
      - coefficient: -0.02727056648532895
        powers: {alpha: 1, beta: 1, rudder: 1}
      - coefficient: 62.4323314616121
        powers: {alpha: 5, rudder: 2}
      - coefficient: -55.95291650275749
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 4.223511486463052
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -563.8301483808704
        powers: {alpha: 5, beta: 1, rudder: 3}
      - coefficient: 2.1823299687829425
        powers: {alpha: 2, beta: 2, rudder: 2}
      - coefficient: -36.29658736352684
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: 186.82635729815223
        powers: {alpha: 4, beta: 1, rudder: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    CY:
    - kind: polynomial
      name: CY_damage_rudder_0
      terms:
      - coefficient: 0.10704830858078723
        powers: {beta: 1}
      - coefficient: -1.4371742680667607
        powers: {alpha: 3, beta: 1}
      - coefficient: 1.0121002844690676
        powers: {beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CY_damage_rudder_1
      terms:
      - coefficient: -0.2192622406464047
        powers: {r_hat: 1}
      - coefficient: -377.47915974659423
        powers: {alpha: 6, r_hat: 1}
      - coefficient: 4.230541006990619
        powers: {r_hat: 3}
      - coefficient: 271.74686203341844
        powers: {alpha: 5, r_hat: 1}
      - coefficient: -19.22368105942414
        powers: {alpha: 3, r_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CY_damage_rudder_2
      terms:
      - coefficient: -0.22282731939759556
        powers: {r_hat: 1}
      - coefficient: 3363.129326908035
        powers: {alpha: 6, r_hat: 1}
      - coefficient: 1832.1187712167514
        powers: {alpha: 4, r_hat: 1}
      - coefficient: 1.9864454254788633
        powers: {alpha: 1, r_hat: 1}
      - coefficient: -4325.830031625772
        powers: {alpha: 5, r_hat: 1}
      - coefficient: -251.97894923169463
        powers: {alpha: 3, r_hat: 1}
      - coefficient: -6.125194409216126
        powers: {alpha: 2, r_hat: 1}
      - coefficient: -2.0509614269553116e-12
        powers: {r_hat: 3}
      - coefficient: -2.5545537357401308e-08
        powers: {r_hat: 7}
      - coefficient: 4.5195968460610657e-10
        powers: {r_hat: 5}
      - coefficient: 4.886867973039991e-08
        powers: {alpha: 6, r_hat: 3}
      - coefficient: -6.472099556385924e-08
        powers: {alpha: 5, r_hat: 3}
      - coefficient: 2.9288604681965143e-08
        powers: {alpha: 4, r_hat: 3}
      - coefficient: -4.842172022218572e-09
        powers: {alpha: 3, r_hat: 3}
      - coefficient: 2.8223944181221345e-11
        powers: {alpha: 1, r_hat: 3}
      - coefficient: 6.647340601829976e-11
        powers: {alpha: 2, r_hat: 3}
      - coefficient: 7.150729718641599e-10
        powers: {alpha: 2, r_hat: 5}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CY_damage_rudder_3
      terms:
      - coefficient: -0.30846865279632646
        powers: {rudder: 1}
      - coefficient: -0.901073048882062
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.25340432972444926
        powers: {rudder: 3}
      - coefficient: -472.2471086727649
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 184.00731742865725
        powers: {alpha: 6, rudder: 1}
      - coefficient: 0.7297625756143863
        powers: {beta: 2, rudder: 1}
      - coefficient: -5.527916886602134
        powers: {alpha: 3, rudder: 1}
      - coefficient: -0.2650863264427914
        powers: {beta: 1, rudder: 2}
      - coefficient: 0.4862327452253057
        powers: {alpha: 1, beta: 1, rudder: 2}
      - coefficient: -0.9588267273043576
        powers: {beta: 2, rudder: 3}
      - coefficient: -231.64991066447232
        powers: {alpha: 5, rudder: 1}
      - coefficient: 86.97693106715639
        powers: {alpha: 4, rudder: 1}
      - coefficient: -1.0642069173591708
        powers: {alpha: 3, rudder: 3}
      - coefficient: -3.7329576278642294
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 460.84896909116713
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 114.79290737231153
        powers: {alpha: 6, beta: 2, rudder: 3}
      - coefficient: -14.940621824943886
        powers: {alpha: 1, beta: 3, rudder: 4}
      - coefficient: 122.00025464735914
        powers: {alpha: 4, beta: 1, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    Cl:
    - kind: polynomial
      name: Cl_damage_rudder_0
      terms:
      - coefficient: 0.016093429740045618
        powers: {beta: 1}
      - coefficient: -0.3823972015284951
        powers: {alpha: 4, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_damage_rudder_1
      terms:
      - coefficient: -0.023125892776291145
        powers: {r_hat: 1}
      validity:
        r_hat: [-0.112, 0.112]
      saturation: {}
      scale: 1.0
      hold: tanh
    - kind: polynomial
      name: Cl_damage_rudder_2
      terms:
      - coefficient: -0.027703807601425
        powers: {rudder: 1}
      - coefficient: -0.049060571594590444
        powers: {alpha: 2, rudder: 3}
      - coefficient: -0.07108427272456602
        powers: {beta: 1, rudder: 2}
      - coefficient: -87.14165096268593
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 0.044317247870660395
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.02582320755650576
        powers: {rudder: 3}
      - coefficient: 61.566736538150785
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 0.18488786778828903
        powers: {beta: 1, rudder: 4}
      - coefficient: 0.06675769514896993
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.2836786649424573
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -4.157694675246735
        powers: {alpha: 3, beta: 1, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    Cm:
    - kind: polynomial
      name: Cm_damage_rudder_1
      terms:
      - coefficient: -0.1770376921427331
        powers: {rudder: 2}
      - coefficient: -2.7594607807520775
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 0.5522254298133477
        powers: {alpha: 2, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    Cn:
    - kind: polynomial
      name: Cn_damage_rudder_0
      terms:
      - coefficient: -0.05149596420325693
        powers: {beta: 1}
      - coefficient: -1.3080181535890891
        powers: {alpha: 2, beta: 1}
      - coefficient: -0.641323328830932
        powers: {beta: 3}
      - coefficient: 742.8633129007907
        powers: {alpha: 6, beta: 3}
      - coefficient: 3.400611903427767
        powers: {alpha: 3, beta: 1}
      - coefficient: 24.655747232974218
        powers: {alpha: 2, beta: 3}
      - coefficient: -533.8614689620639
        powers: {alpha: 5, beta: 3}
      - coefficient: -4.228364789228668
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.1046514888320418
        powers: {alpha: 1, beta: 1}
      - coefficient: -2.801992867668941
        powers: {alpha: 1, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cn_damage_rudder_1
      terms:
      - coefficient: 0.12306999567538685
        powers: {r_hat: 1}
      - coefficient: -8.824470768902303
        powers: {r_hat: 3}
      - coefficient: 18.465148148779782
        powers: {alpha: 1, r_hat: 3}
      - coefficient: 26.185566389702704
        powers: {r_hat: 4}
      - coefficient: -63.4646462077319
        powers: {alpha: 1, r_hat: 4}
      - coefficient: -85.87259975612251
        powers: {alpha: 4, r_hat: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cn_damage_rudder_2
      terms:
      - coefficient: 0.15867771750304338
        powers: {rudder: 1}
      - coefficient: 0.47507073157839075
        powers: {alpha: 2, rudder: 1}
      - coefficient: -0.12658767295061174
        powers: {rudder: 3}
      - coefficient: 0.20999076822114462
        powers: {beta: 1, rudder: 2}
      - coefficient: 2.17830741828827
        powers: {alpha: 2, beta: 1, rudder: 2}
      - coefficient: -0.3715776470300644
        powers: {beta: 2, rudder: 1}
      - coefficient: -1.093369488317532
        powers: {alpha: 1, beta: 2, rudder: 3}
      - coefficient: -143.38986989585968
        powers: {alpha: 6, rudder: 1}
      - coefficient: 8.202804895638613
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.1527015094375911
        powers: {alpha: 1, rudder: 3}
      - coefficient: 188.72813883207243
        powers: {alpha: 5, rudder: 1}
      - coefficient: -77.5554688912352
        powers: {alpha: 4, rudder: 1}
      - coefficient: -0.07997471078242491
        powers: {alpha: 1, rudder: 1}
      - coefficient: -2.99975305594737
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -0.33812564744703555
        powers: {beta: 1, rudder: 4}
      - coefficient: -635.4365556039385
        powers: {alpha: 6, beta: 1, rudder: 4}
      - coefficient: 0.6294599310405442
        powers: {beta: 2, rudder: 3}
      - coefficient: 959.9598143502591
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -71.28564256859032
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -7.460405576459225
        powers: {alpha: 3, rudder: 3}
      - coefficient: 119.56530603319008
        powers: {alpha: 6, rudder: 3}
      - coefficient: -54.52671462007143
        powers: {alpha: 4, beta: 1, rudder: 2}
      - coefficient: 0.9018646020364702
        powers: {alpha: 1, beta: 2, rudder: 1}
      - coefficient: -1306.2425536059789
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 567.0348943762227
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 387.12706483148503
        powers: {alpha: 5, beta: 1, rudder: 4}
      - coefficient: -148.39332195961308
        powers: {alpha: 5, rudder: 3}
      - coefficient: 59.0884570710453
        powers: {alpha: 4, rudder: 3}
      - coefficient: -7.122433926291384
        powers: {alpha: 2, beta: 1, rudder: 4}
      - coefficient: 83.72792657688727
        powers: {alpha: 5, beta: 1, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
- name: vertical_tail
  description: 'Vertical Tail Off (DesignSim dC6_damage case 2): bas, ddscale and ddinc increments; surfaces
    lost: rudder; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_vertical_tail_0
      terms:
      - coefficient: 1.9006525426874832
        powers: {beta: 4}
      - coefficient: -0.36997739275381053
        powers: {alpha: 1, beta: 2}
      - coefficient: -0.2415333237729384
        powers: {beta: 2}
      - coefficient: 0.0018311543758688725
        powers: {}
      - coefficient: 2.923132188873104
        powers: {alpha: 2, beta: 2}
      - coefficient: -10.826889732282051
        powers: {alpha: 2, beta: 4}
      - coefficient: -2.472051403889605
        powers: {alpha: 3, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CX_damage_vertical_tail_1
      terms:
      - coefficient: 0.08158360565937281
        powers: {rudder: 2}
      - coefficient: -1.1325805943887046
        powers: {alpha: 2, rudder: 2}
      - coefficient: -0.05514663606610444
        powers: {beta: 1, rudder: 1}
      - coefficient: -4.90969038101286
        powers: {alpha: 2, beta: 1, rudder: 3}
      - coefficient: -26.982087458770337
        powers: {alpha: 6, rudder: 2}
      - coefficient: 13.201215840203917
        powers: {alpha: 3, rudder: 2}
      - coefficient: 463.9300911281428
        powers: {alpha: 6, beta: 1, rudder: 3}
      - coefficient: 0.7424667280763816
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: -190.7561296751641
        powers: {alpha: 6, rudder: 4}
      - coefficient: -0.15076988919153472
        powers: {alpha: 1, rudder: 2}
      - coefficient: 0.3793497677624291
        powers: {alpha: 1, rudder: 4}
      - coefficient: -0.0612232569173006
        powers: {rudder: 4}
      - coefficient: -8.862594183575748
        powers: {alpha: 3, beta: 2, rudder: 2}
      - coefficient: 163.58199368055833
        powers: {alpha: 5, rudder: 4}
      - coefficient: -29.543372152532616
        powers: {alpha: 3, rudder: 4}
      - coefficient: -1.3652100217709173
        powers: {alpha: 1, beta: 3, rudder: 3}
      - coefficient: 5.805719294078494
        powers: {alpha: 5, beta: 2, rudder: 2}
      - coefficient: 23.453797532503557
        powers: {alpha: 4, beta: 2, rudder: 4}
      - coefficient: -45.67516777367944
        powers: {alpha: 4, rudder: 2}
      - coefficient: 5.500820482701689
        powers: {alpha: 2, rudder: 4}
      - coefficient: 79.47727987301116
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 0.07444532133364062
        powers: {beta: 1, rudder: 3}
      - coefficient: -0.02727056648532895
        powers: {alpha: 1, beta: 1, rudder: 1}
      - coefficient: 62.4323314616121
        powers: {alpha: 5, rudder: 2}
      - coefficient: -55.95291650275749
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 4.223511486463052
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -563.8301483808704
        powers: {alpha: 5, beta: 1, rudder: 3}
      - coefficient: 2.1823299687829425
        powers: {alpha: 2, beta: 2, rudder: 2}
      - coefficient: -36.29658736352684
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: 186.82635729815223
        powers: {alpha: 4, beta: 1, rudder: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    CY:
    - kind: polynomial
      name: CY_damage_vertical_tail_0
      terms:
      - coefficient: 0.6468541272253271
        powers: {beta: 1}
      - coefficient: -3.0784026262071547
        powers: {alpha: 2, beta: 1}
      - coefficient: -288.4132961363521
        powers: {alpha: 4, beta: 3}
      - coefficient: 674.3392540465592
        powers: {alpha: 5, beta: 3}
      - coefficient: 0.32799558466712975
        powers: {alpha: 1, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CY_damage_vertical_tail_1
      terms:
      - coefficient: -0.5936877664635304
        powers: {r_hat: 1}
      - coefficient: 26.83730002961572
        powers: {alpha: 5, r_hat: 1}
      - coefficient: -0.9205481732793817
        powers: {alpha: 1, r_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CY_damage_vertical_tail_2
      terms:
      - coefficient: -0.30846865279632646
        powers: {rudder: 1}
      - coefficient: -0.901073048882062
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.25340432972444926
        powers: {rudder: 3}
      - coefficient: -472.2471086727649
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 184.00731742865725
        powers: {alpha: 6, rudder: 1}
      - coefficient: 0.7297625756143863
        powers: {beta: 2, rudder: 1}
      - coefficient: -5.527916886602134
        powers: {alpha: 3, rudder: 1}
      - coefficient: -0.2650863264427914
        powers: {beta: 1, rudder: 2}
      - coefficient: 0.4862327452253057
        powers: {alpha: 1, beta: 1, rudder: 2}
      - coefficient: -0.9588267273043576
        powers: {beta: 2, rudder: 3}
      - coefficient: -231.64991066447232
        powers: {alpha: 5, rudder: 1}
      - coefficient: 86.97693106715639
        powers: {alpha: 4, rudder: 1}
      - coefficient: -1.0642069173591708
        powers: {alpha: 3, rudder: 3}
      - coefficient: -3.7329576278642294
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 460.84896909116713
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 114.79290737231153
        powers: {alpha: 6, beta: 2, rudder: 3}
      - coefficient: -14.940621824943886
        powers: {alpha: 1, beta: 3, rudder: 4}
      - coefficient: 122.00025464735914
        powers: {alpha: 4, beta: 1, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    Cl:
    - kind: polynomial
      name: Cl_damage_vertical_tail_0
      terms:
      - coefficient: 0.0700436504041025
        powers: {beta: 1}
      - coefficient: -0.21368508753765686
        powers: {alpha: 2, beta: 1}
      - coefficient: -0.2113339048820301
        powers: {beta: 3}
      - coefficient: 0.5956863291294092
        powers: {alpha: 1, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_damage_vertical_tail_1
      terms:
      - coefficient: -0.04945475376100835
        powers: {r_hat: 1}
      - coefficient: -0.17223200133407426
        powers: {alpha: 1, r_hat: 1}
      - coefficient: -5.95588086389149
        powers: {alpha: 3, r_hat: 1}
      - coefficient: 11.013537073197227
        powers: {alpha: 5, r_hat: 1}
      - coefficient: 1.993221691143076
        powers: {alpha: 2, r_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_damage_vertical_tail_2
      terms:
      - coefficient: -0.027703807601425
        powers: {rudder: 1}
      - coefficient: -0.049060571594590444
        powers: {alpha: 2, rudder: 3}
      - coefficient: -0.07108427272456602
        powers: {beta: 1, rudder: 2}
      - coefficient: -87.14165096268593
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 0.044317247870660395
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.02582320755650576
        powers: {rudder: 3}
      - coefficient: 61.566736538150785
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 0.18488786778828903
        powers: {beta: 1, rudder: 4}
      - coefficient: 0.06675769514896993
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.2836786649424573
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -4.157694675246735
        powers: {alpha: 3, beta: 1, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    Cm:
    - kind: polynomial
      name: Cm_damage_vertical_tail_0
      terms:
      - coefficient: 0.027894968152866927
        powers: {}
      - coefficient: -0.11971353410030124
        powers: {alpha: 2}
      - coefficient: 0.36640179273901247
        powers: {beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_damage_vertical_tail_1
      terms:
      - coefficient: -0.1770376921427331
        powers: {rudder: 2}
      - coefficient: -2.7594607807520775
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 0.5522254298133477
        powers: {alpha: 2, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
    Cn:
    - kind: polynomial
      name: Cn_damage_vertical_tail_0
      terms:
      - coefficient: -0.328159114939594
        powers: {beta: 1}
      - coefficient: 0.3193002293670956
        powers: {alpha: 2, beta: 1}
      - coefficient: -1861.6358821666881
        powers: {alpha: 6, beta: 3}
      - coefficient: 3262.3556626207114
        powers: {alpha: 5, beta: 3}
      - coefficient: 0.1886068471755979
        powers: {alpha: 1, beta: 1}
      - coefficient: 351.5093465614528
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.3021923020395486
        powers: {beta: 3}
      - coefficient: -32.195511216871836
        powers: {alpha: 3, beta: 1}
      - coefficient: -1963.0702417996263
        powers: {alpha: 4, beta: 3}
      - coefficient: 398.3771471992448
        powers: {alpha: 3, beta: 3}
      - coefficient: 6.665270925301429
        powers: {alpha: 2, beta: 3}
      - coefficient: -488.7327808752779
        powers: {alpha: 5, beta: 1}
      - coefficient: 222.51886133790273
        powers: {alpha: 4, beta: 1}
      - coefficient: -6.164448850285675
        powers: {alpha: 1, beta: 3}
      - coefficient: -3.314472045000021e-10
        powers: {alpha: 6, beta: 2}
      - coefficient: 5.669317513902321e-09
        powers: {alpha: 6, beta: 4}
      - coefficient: 4.050012421114534e-10
        powers: {alpha: 5, beta: 2}
      - coefficient: -6.821756720118816e-09
        powers: {alpha: 5, beta: 4}
      - coefficient: 2.6813834985836385e-09
        powers: {alpha: 4, beta: 4}
      - coefficient: -3.5103023574220186e-10
        powers: {alpha: 3, beta: 4}
      - coefficient: 2.3193840040512437e-11
        powers: {alpha: 3, beta: 2}
      - coefficient: -1.6393315506288146e-10
        powers: {alpha: 4, beta: 2}
      - coefficient: 3.341390980941954e-12
        powers: {alpha: 2, beta: 4}
      - coefficient: -5.114128657464064e-13
        powers: {alpha: 2, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cn_damage_vertical_tail_1
      terms:
      - coefficient: 0.32373658993140597
        powers: {r_hat: 1}
      - coefficient: -13.241496958553848
        powers: {r_hat: 3}
      - coefficient: 44.60547121743586
        powers: {alpha: 1, r_hat: 3}
      - coefficient: -527.3106869909303
        powers: {alpha: 6, r_hat: 3}
      - coefficient: 139.66513726318857
        powers: {r_hat: 4}
      - coefficient: -0.15027879838338357
        powers: {r_hat: 2}
      - coefficient: -114.00149214140019
        powers: {alpha: 6, r_hat: 1}
      - coefficient: -0.125685953448007
        powers: {alpha: 1, r_hat: 1}
      - coefficient: 73249.13201044896
        powers: {alpha: 6, r_hat: 4}
      - coefficient: 0.27809407022218124
        powers: {alpha: 1, r_hat: 2}
      - coefficient: -149148.92120345315
        powers: {alpha: 5, r_hat: 4}
      - coefficient: 63.940195475993356
        powers: {alpha: 2, r_hat: 3}
      - coefficient: 230.9082341390572
        powers: {alpha: 5, r_hat: 1}
      - coefficient: 30.97255277315058
        powers: {alpha: 3, r_hat: 1}
      - coefficient: -149.56949676719165
        powers: {alpha: 4, r_hat: 1}
      - coefficient: 148094.66881518098
        powers: {r_hat: 7}
      - coefficient: -2148.8545837613015
        powers: {alpha: 1, r_hat: 5}
      - coefficient: -2584.834727048915
        powers: {r_hat: 5}
      - coefficient: -4679.7553095365765
        powers: {r_hat: 6}
      - coefficient: 10049.613503519893
        powers: {alpha: 1, r_hat: 6}
      - coefficient: -22369.981561885445
        powers: {alpha: 3, r_hat: 4}
      - coefficient: 98746.49791607307
        powers: {alpha: 4, r_hat: 4}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        r_hat: [-0.112, 0.112]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cn_damage_vertical_tail_2
      terms:
      - coefficient: 0.15867771750304338
        powers: {rudder: 1}
      - coefficient: 0.47507073157839075
        powers: {alpha: 2, rudder: 1}
      - coefficient: -0.12658767295061174
        powers: {rudder: 3}
      - coefficient: 0.20999076822114462
        powers: {beta: 1, rudder: 2}
      - coefficient: 2.17830741828827
        powers: {alpha: 2, beta: 1, rudder: 2}
      - coefficient: -0.3715776470300644
        powers: {beta: 2, rudder: 1}
      - coefficient: -1.093369488317532
        powers: {alpha: 1, beta: 2, rudder: 3}
      - coefficient: -143.38986989585968
        powers: {alpha: 6, rudder: 1}
      - coefficient: 8.202804895638613
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.1527015094375911
        powers: {alpha: 1, rudder: 3}
      - coefficient: 188.72813883207243
        powers: {alpha: 5, rudder: 1}
      - coefficient: -77.5554688912352
        powers: {alpha: 4, rudder: 1}
      - coefficient: -0.07997471078242491
        powers: {alpha: 1, rudder: 1}
      - coefficient: -2.99975305594737
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -0.33812564744703555
        powers: {beta: 1, rudder: 4}
      - coefficient: -635.4365556039385
        powers: {alpha: 6, beta: 1, rudder: 4}
      - coefficient: 0.6294599310405442
        powers: {beta: 2, rudder: 3}
      - coefficient: 959.9598143502591
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -71.28564256859032
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -7.460405576459225
        powers: {alpha: 3, rudder: 3}
      - coefficient: 119.56530603319008
        powers: {alpha: 6, rudder: 3}
      - coefficient: -54.52671462007143
        powers: {alpha: 4, beta: 1, rudder: 2}
      - coefficient: 0.9018646020364702
        powers: {alpha: 1, beta: 2, rudder: 1}
      - coefficient: -1306.2425536059789
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 567.0348943762227
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 387.12706483148503
        powers: {alpha: 5, beta: 1, rudder: 4}
      - coefficient: -148.39332195961308
        powers: {alpha: 5, rudder: 3}
      - coefficient: 59.0884570710453
        powers: {alpha: 4, rudder: 3}
      - coefficient: -7.122433926291384
        powers: {alpha: 2, beta: 1, rudder: 4}
      - coefficient: 83.72792657688727
        powers: {alpha: 5, beta: 1, rudder: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
- name: left_outboard_flap
  description: 'Left Outboard Flap Off (DesignSim dC6_damage case 3): bas, ddscale and ddinc increments;
    mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_left_outboard_flap_0
      terms:
      - coefficient: -0.002865025608225369
        powers: {}
      - coefficient: -157.24621193485862
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.35883313770897657
        powers: {alpha: 2, beta: 1}
      - coefficient: 0.0014850133994910588
        powers: {beta: 1}
      - coefficient: 193.42159919207043
        powers: {alpha: 5, beta: 1}
      - coefficient: -0.028243276976719082
        powers: {alpha: 2}
      - coefficient: -0.06069897527153457
        powers: {alpha: 1}
      - coefficient: 4.870027859630268
        powers: {alpha: 3}
      - coefficient: -32.88554615361124
        powers: {alpha: 6}
      - coefficient: -25.304112929910733
        powers: {alpha: 4}
      - coefficient: 48.742979421728194
        powers: {alpha: 5}
      - coefficient: -74.33607205076815
        powers: {alpha: 4, beta: 1}
      - coefficient: 3422.0556600023297
        powers: {alpha: 6, beta: 3}
      - coefficient: -0.03954382226087979
        powers: {alpha: 1, beta: 1}
      - coefficient: -4546.096856922755
        powers: {alpha: 5, beta: 3}
      - coefficient: 2.0095810490020636
        powers: {alpha: 1, beta: 3}
      - coefficient: -0.1862074415595767
        powers: {beta: 4}
      - coefficient: 593.1514927225824
        powers: {alpha: 6, beta: 2}
      - coefficient: -782.1888879581896
        powers: {alpha: 5, beta: 2}
      - coefficient: 0.5947752849878005
        powers: {alpha: 1, beta: 2}
      - coefficient: -63.49944966723152
        powers: {alpha: 3, beta: 2}
      - coefficient: 363.2099023047444
        powers: {alpha: 4, beta: 2}
      - coefficient: -366.57496596095524
        powers: {alpha: 6, beta: 4}
      - coefficient: 171.2320644621877
        powers: {alpha: 5, beta: 4}
      - coefficient: 0.044700160374462214
        powers: {beta: 3}
      - coefficient: 1960.6295411587394
        powers: {alpha: 4, beta: 3}
      - coefficient: -11.731640779303019
        powers: {alpha: 2, beta: 3}
      - coefficient: -258.3851299762362
        powers: {alpha: 3, beta: 3}
      - coefficient: 8.067159683550601
        powers: {alpha: 3, beta: 1}
      - coefficient: 0.6001429768657465
        powers: {alpha: 2, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    CY:
    - kind: polynomial
      name: CY_damage_left_outboard_flap_0
      terms:
      - coefficient: -0.003324810803659718
        powers: {}
      validity: {}
      saturation: {}
      scale: 1.0
      hold: tanh
    CZ:
    - kind: polynomial
      name: CZ_damage_left_outboard_flap_0
      terms:
      - coefficient: 0.051337226866241294
        powers: {}
      - coefficient: 0.19826723509482047
        powers: {alpha: 1, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation: {}
      scale: 1.0
      hold: tanh
    Cl:
    - kind: polynomial
      name: Cl_damage_left_outboard_flap_0
      terms:
      - coefficient: -0.009248182827574985
        powers: {}
      - coefficient: -19.345271319095378
        powers: {alpha: 6}
      - coefficient: -0.0628090436030894
        powers: {alpha: 1}
      - coefficient: 0.10069391070645656
        powers: {alpha: 2}
      - coefficient: 0.036847853214362056
        powers: {alpha: 1, beta: 1}
      - coefficient: 0.03367662246986839
        powers: {beta: 2}
      - coefficient: 0.0073230371327697545
        powers: {beta: 1}
      - coefficient: -2359.4885986458403
        powers: {alpha: 6, beta: 3}
      - coefficient: -12.689740456614125
        powers: {alpha: 4}
      - coefficient: 2684.7998408637836
        powers: {alpha: 5, beta: 3}
      - coefficient: -0.26937016657682344
        powers: {beta: 4}
      - coefficient: -0.5219555071804152
        powers: {alpha: 1, beta: 3}
      - coefficient: 175.69616931933797
        powers: {alpha: 6, beta: 1}
      - coefficient: -208.03549768984482
        powers: {alpha: 5, beta: 1}
      - coefficient: 26.952659241148275
        powers: {alpha: 5}
      - coefficient: 2.0934523742750417
        powers: {alpha: 3}
      - coefficient: 0.25631506877284366
        powers: {alpha: 1, beta: 2}
      - coefficient: -12.73075230203719
        powers: {alpha: 3, beta: 2}
      - coefficient: 93.08041213150094
        powers: {alpha: 4, beta: 2}
      - coefficient: -0.016185924765193812
        powers: {beta: 3}
      - coefficient: 17.023391286699603
        powers: {alpha: 4, beta: 4}
      - coefficient: -248.91143409666128
        powers: {alpha: 5, beta: 2}
      - coefficient: 4.457420713175705
        powers: {alpha: 2, beta: 3}
      - coefficient: 82.0801628853302
        powers: {alpha: 4, beta: 1}
      - coefficient: -10.966130388202439
        powers: {alpha: 3, beta: 1}
      - coefficient: -962.9452257551067
        powers: {alpha: 4, beta: 3}
      - coefficient: 101.23300775806578
        powers: {alpha: 3, beta: 3}
      - coefficient: -0.1955152777194313
        powers: {alpha: 2, beta: 1}
      - coefficient: -1.7970681808059454
        powers: {alpha: 1, beta: 4}
      - coefficient: 219.15203608306388
        powers: {alpha: 6, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_damage_left_outboard_flap_1
      terms:
      - coefficient: 0.021629145365556206
        powers: {p_hat: 1}
      - coefficient: -0.1914582857371585
        powers: {alpha: 1, p_hat: 1}
      - coefficient: 0.5891409624650266
        powers: {alpha: 2, p_hat: 1}
      - coefficient: -3.802454201107009
        powers: {alpha: 6, p_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    Cm:
    - kind: polynomial
      name: Cm_damage_left_outboard_flap_0
      terms:
      - coefficient: 0.02804501042275705
        powers: {}
      - coefficient: 0.052441627589880836
        powers: {beta: 1}
      - coefficient: -2.043539560457452
        powers: {alpha: 3, beta: 1}
      - coefficient: 0.12435457696877014
        powers: {alpha: 1}
      - coefficient: -0.4625746611177175
        powers: {beta: 2}
      - coefficient: -0.3112819190146022
        powers: {alpha: 2}
      - coefficient: 1.985683927427262
        powers: {alpha: 2, beta: 2}
      - coefficient: 0.44355956210170816
        powers: {alpha: 1, beta: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    Cn:
    - kind: polynomial
      name: Cn_damage_left_outboard_flap_0
      terms:
      - coefficient: -0.0017237000856423637
        powers: {}
      - coefficient: 0.022552984631884702
        powers: {alpha: 2}
      - coefficient: 11.860411909264075
        powers: {alpha: 6, beta: 1}
      - coefficient: -5.373768924085341
        powers: {alpha: 5, beta: 1}
      - coefficient: 0.004102650471759429
        powers: {beta: 1}
      - coefficient: -0.004479290398979601
        powers: {alpha: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
- name: left_wingtip
  description: 'Left Wingtip(25%) Off (DesignSim dC6_damage case 4): bas, ddscale and ddinc increments;
    surfaces lost: left aileron; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_left_wingtip_0
      terms:
      - coefficient: -0.00040418213773769267
        powers: {}
      - coefficient: 5.4196584201323175
        powers: {alpha: 3}
      - coefficient: -0.06130094050969868
        powers: {alpha: 1}
      - coefficient: -17.018372974750253
        powers: {alpha: 4}
      - coefficient: 19.501499080693687
        powers: {alpha: 5}
      - coefficient: -0.3786342771174551
        powers: {alpha: 2}
      - coefficient: -0.15433550864341242
        powers: {beta: 2}
      - coefficient: -8.014183495152128
        powers: {alpha: 4, beta: 1}
      - coefficient: 0.0012636727636240548
        powers: {beta: 1}
      - coefficient: 20.604978430017972
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.6616031244998901
        powers: {alpha: 2, beta: 1}
      - coefficient: 1.8085895536148977
        powers: {beta: 4}
      - coefficient: 266.42923382965
        powers: {alpha: 4, beta: 3}
      - coefficient: -6.405353450088572
        powers: {alpha: 6}
      - coefficient: -0.015790628257038697
        powers: {beta: 3}
      - coefficient: 966.331896148146
        powers: {alpha: 5, beta: 2}
      - coefficient: -16973.386737658937
        powers: {alpha: 5, beta: 4}
      - coefficient: -455.1064733493855
        powers: {alpha: 6, beta: 3}
      - coefficient: -0.007122768999618904
        powers: {alpha: 1, beta: 1}
      - coefficient: -3.480133320740578
        powers: {alpha: 2, beta: 3}
      - coefficient: 0.7880747270294229
        powers: {alpha: 1, beta: 3}
      - coefficient: -70.52532251483346
        powers: {alpha: 3, beta: 3}
      - coefficient: 1.4478276436087218
        powers: {alpha: 1, beta: 4}
      - coefficient: -990.4637508520539
        powers: {alpha: 6, beta: 2}
      - coefficient: -211.25430246566754
        powers: {alpha: 4, beta: 2}
      - coefficient: 10.686551850442964
        powers: {alpha: 2, beta: 2}
      - coefficient: -32.012822715364514
        powers: {alpha: 3, beta: 2}
      - coefficient: 16133.83997809623
        powers: {alpha: 6, beta: 4}
      - coefficient: 4867.831622391636
        powers: {alpha: 4, beta: 4}
      - coefficient: -116.75513875234087
        powers: {alpha: 2, beta: 4}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CX_damage_left_wingtip_1
      terms:
      - coefficient: 0.28590774356048276
        powers: {alpha: 1, aileron: 2, beta: 1}
      - coefficient: 325.6868090823206
        powers: {alpha: 6, aileron: 2}
      - coefficient: -0.018008989607777345
        powers: {aileron: 2}
      - coefficient: 0.24102520645185807
        powers: {aileron: 4}
      - coefficient: -1033.6614901197202
        powers: {alpha: 6, aileron: 4}
      - coefficient: -278.4241606252817
        powers: {alpha: 5, aileron: 2}
      - coefficient: -0.7048802565019404
        powers: {alpha: 1, aileron: 2}
      - coefficient: 44.24646344570903
        powers: {alpha: 4, aileron: 1}
      - coefficient: -6.944396672447867
        powers: {alpha: 2, aileron: 2}
      - coefficient: 1038.2236320111406
        powers: {alpha: 4, aileron: 4}
      - coefficient: 7.143040248740089
        powers: {alpha: 1, aileron: 4}
      - coefficient: -516.4495908336944
        powers: {alpha: 3, aileron: 4}
      - coefficient: -0.13040033530002032
        powers: {aileron: 2, beta: 1}
      - coefficient: 1.119350639168347
        powers: {aileron: 4, beta: 1}
      - coefficient: -1.9508604200489295
        powers: {aileron: 4, beta: 2}
      - coefficient: 139.49471347543954
        powers: {alpha: 5, aileron: 2, beta: 2}
      - coefficient: -0.03896860200901609
        powers: {alpha: 1, aileron: 3}
      - coefficient: 0.01418654377444515
        powers: {alpha: 1, aileron: 1, beta: 1}
      - coefficient: 47.9663197696293
        powers: {alpha: 2, aileron: 4}
      - coefficient: 45.88755271224499
        powers: {alpha: 3, aileron: 2}
      - coefficient: 30.894846875235302
        powers: {alpha: 2, aileron: 2, beta: 2}
      - coefficient: -103.19136474945343
        powers: {alpha: 3, aileron: 2, beta: 2}
      - coefficient: -49.556571013257205
        powers: {alpha: 5, aileron: 2, beta: 1}
      - coefficient: -4.336825598527746
        powers: {alpha: 2, aileron: 2, beta: 1}
      - coefficient: 38.423816436059404
        powers: {alpha: 4, aileron: 2, beta: 1}
      - coefficient: -8.210380208602304
        powers: {alpha: 3, aileron: 1}
      - coefficient: 57.050874858509644
        powers: {alpha: 6, aileron: 1}
      - coefficient: -85.6893360223815
        powers: {alpha: 5, aileron: 1}
      - coefficient: 241.47321956139734
        powers: {alpha: 5, aileron: 4, beta: 2}
      - coefficient: 0.09867656291629452
        powers: {alpha: 1, aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    CY:
    - kind: polynomial
      name: CY_damage_left_wingtip_0
      terms:
      - coefficient: -0.05614974692983531
        powers: {alpha: 1}
      - coefficient: 0.08752522827910225
        powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CY_damage_left_wingtip_1
      terms:
      - coefficient: -0.04550718702685362
        powers: {aileron: 2}
      - coefficient: 0.009923336722118363
        powers: {aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
      hold: rational
    CZ:
    - kind: polynomial
      name: CZ_damage_left_wingtip_0
      terms:
      - coefficient: 0.34708791398071065
        powers: {alpha: 1}
      - coefficient: -0.48614204705445646
        powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CZ_damage_left_wingtip_1
      terms:
      - coefficient: -0.08319766839834875
        powers: {aileron: 1}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
      saturation: {}
      scale: 1.0
      hold: tanh
    Cl:
    - kind: polynomial
      name: Cl_damage_left_wingtip_0
      terms:
      - coefficient: -0.19742654998667236
        powers: {alpha: 1}
      - coefficient: -0.09749960849315571
        powers: {alpha: 2}
      - coefficient: -0.05849808925481547
        powers: {beta: 3}
      - coefficient: 0.0008165261453288079
        powers: {}
      - coefficient: 9.079405538186473
        powers: {alpha: 6}
      - coefficient: 4.661140150448491
        powers: {alpha: 3}
      - coefficient: 0.012488625644872258
        powers: {beta: 1}
      - coefficient: -0.9716798435307142
        powers: {alpha: 2, beta: 1}
      - coefficient: -10.822480275688768
        powers: {alpha: 4}
      - coefficient: -1241.5434255563869
        powers: {alpha: 6, beta: 3}
      - coefficient: 0.0814671202239098
        powers: {alpha: 1, beta: 1}
      - coefficient: -1030.6657009526634
        powers: {alpha: 6, beta: 2}
      - coefficient: -323.54652364321163
        powers: {alpha: 4, beta: 2}
      - coefficient: 0.7006628201660039
        powers: {alpha: 1, beta: 2}
      - coefficient: -557.1892419954532
        powers: {alpha: 3, beta: 4}
      - coefficient: -407.5263433294167
        powers: {alpha: 4, beta: 3}
      - coefficient: -2.987038972158321
        powers: {alpha: 3, beta: 1}
      - coefficient: 17257.378174566053
        powers: {alpha: 6, beta: 4}
      - coefficient: 7224.163550247339
        powers: {alpha: 4, beta: 4}
      - coefficient: 1.6047248315256855
        powers: {alpha: 5}
      - coefficient: 10.307394656370894
        powers: {alpha: 2, beta: 3}
      - coefficient: 45.499115636199974
        powers: {alpha: 4, beta: 1}
      - coefficient: 109.75765248434982
        powers: {alpha: 6, beta: 1}
      - coefficient: -128.26457484343695
        powers: {alpha: 5, beta: 1}
      - coefficient: -20353.739243534055
        powers: {alpha: 5, beta: 4}
      - coefficient: 1122.0413954737269
        powers: {alpha: 5, beta: 2}
      - coefficient: 4.185837521157815
        powers: {alpha: 2, beta: 2}
      - coefficient: -67.46144739549504
        powers: {alpha: 2, beta: 4}
      - coefficient: -0.010074925321677376
        powers: {beta: 2}
      - coefficient: 1362.6911602331807
        powers: {alpha: 5, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_damage_left_wingtip_1
      terms:
      - coefficient: 0.10093371583334348
        powers: {p_hat: 1}
      - coefficient: 0.33611507877130653
        powers: {alpha: 1, p_hat: 1}
      - coefficient: -26.304004634775925
        powers: {alpha: 3, p_hat: 1}
      - coefficient: -5.293707234145326
        powers: {alpha: 2, p_hat: 1}
      - coefficient: 287.5171447340633
        powers: {alpha: 4, p_hat: 1}
      - coefficient: 545.3984185177059
        powers: {alpha: 6, p_hat: 1}
      - coefficient: -707.6162263465937
        powers: {alpha: 5, p_hat: 1}
      - coefficient: -127.48431848618425
        powers: {alpha: 6, p_hat: 2}
      - coefficient: 141.20326225548402
        powers: {alpha: 5, p_hat: 2}
      - coefficient: -50.723105524199504
        powers: {alpha: 4, p_hat: 2}
      - coefficient: 0.2555537574825426
        powers: {alpha: 2, p_hat: 2}
      - coefficient: -0.00020620419031539786
        powers: {p_hat: 2}
      - coefficient: -0.04415268507198646
        powers: {alpha: 1, p_hat: 2}
      - coefficient: 5.529240711198994
        powers: {alpha: 3, p_hat: 2}
      - coefficient: 106228.31192111061
        powers: {alpha: 6, p_hat: 6}
      - coefficient: -518.8928292541394
        powers: {alpha: 4, p_hat: 4}
      - coefficient: -0.4516780164709054
        powers: {alpha: 1, p_hat: 4}
      - coefficient: -117659.8374683581
        powers: {alpha: 5, p_hat: 6}
      - coefficient: 1444.4967323807093
        powers: {alpha: 5, p_hat: 4}
      - coefficient: 36.790918796289176
        powers: {alpha: 1, p_hat: 6}
      - coefficient: 2.6142920408110744
        powers: {alpha: 2, p_hat: 4}
      - coefficient: -212.94418342836636
        powers: {alpha: 2, p_hat: 6}
      - coefficient: 56.5636376990625
        powers: {alpha: 3, p_hat: 4}
      - coefficient: -4607.326734540509
        powers: {alpha: 3, p_hat: 6}
      - coefficient: -1304.153165097169
        powers: {alpha: 6, p_hat: 4}
      - coefficient: 42265.8248873758
        powers: {alpha: 4, p_hat: 6}
      - coefficient: 0.17182287751510048
        powers: {p_hat: 6}
      - coefficient: -0.0021094503304187537
        powers: {p_hat: 4}
      - coefficient: 1.2959711625114053e-13
        powers: {p_hat: 3}
      - coefficient: -1.1017207405762923e-11
        powers: {p_hat: 5}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        p_hat: [-0.107, 0.107]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        p_hat: [-0.107, 0.107]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cl_damage_left_wingtip_2
      terms:
      - coefficient: 0.04030403352012825
        powers: {aileron: 1}
      - coefficient: 4.520931801159181
        powers: {alpha: 6, aileron: 3}
      - coefficient: -0.07454555466104984
        powers: {aileron: 4}
      - coefficient: -0.9283186945483527
        powers: {alpha: 2, aileron: 3}
      - coefficient: 0.0358813177313746
        powers: {aileron: 2}
      - coefficient: -8.442653712780919
        powers: {alpha: 5, aileron: 1}
      - coefficient: -0.5598090046124649
        powers: {alpha: 2, aileron: 1}
      - coefficient: 6.163597286214107
        powers: {alpha: 4, aileron: 1}
      - coefficient: -26.226893521311784
        powers: {alpha: 6, aileron: 4}
      - coefficient: -0.040580173047908064
        powers: {aileron: 2, beta: 1}
      - coefficient: -0.02652530180433434
        powers: {aileron: 1, beta: 1}
      - coefficient: 0.08524344075959901
        powers: {alpha: 1, aileron: 1, beta: 1}
      - coefficient: -0.4592382857084261
        powers: {alpha: 2, aileron: 1, beta: 2}
      - coefficient: 2.087689585228569
        powers: {alpha: 3, aileron: 2, beta: 2}
      - coefficient: -1.2349426116852082
        powers: {alpha: 2, aileron: 2}
      - coefficient: 2.0402007950000867
        powers: {alpha: 3, aileron: 2}
      - coefficient: 2.245011394593593
        powers: {alpha: 2, aileron: 4}
      - coefficient: -100.19038833330406
        powers: {alpha: 5, aileron: 3, beta: 3}
      - coefficient: 0.4545048355851284
        powers: {alpha: 1, aileron: 3}
      - coefficient: -0.04590084147020198
        powers: {aileron: 3}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    Cm:
    - kind: polynomial
      name: Cm_damage_left_wingtip_0
      terms:
      - coefficient: 0.2839300421690257
        powers: {alpha: 1}
      - coefficient: -0.42296019537403773
        powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_damage_left_wingtip_1
      terms:
      - coefficient: -0.06612543297788406
        powers: {aileron: 1}
      - coefficient: 0.5062019586999615
        powers: {aileron: 2}
      - coefficient: -3.6755723417261397
        powers: {aileron: 4}
      validity:
        aileron: [-0.3490658503988659, 0.3490658503988659]
      saturation:
        aileron: [-0.3490658503988659, 0.3490658503988659]
      scale: 1.0
      hold: rational
    Cn:
    - kind: polynomial
      name: Cn_damage_left_wingtip_0
      terms:
      - coefficient: 0.08016600706272103
        powers: {alpha: 2, beta: 1}
      - coefficient: 2.1113453362868584
        powers: {alpha: 6}
      - coefficient: -0.5770905055902978
        powers: {alpha: 3, beta: 2}
      - coefficient: -0.8090633885866195
        powers: {alpha: 2, beta: 3}
      - coefficient: -1.7757202978266027
        powers: {alpha: 4}
      - coefficient: -0.020900826410448835
        powers: {alpha: 1}
      - coefficient: 0.7206730980457143
        powers: {alpha: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
- name: left_elevator
  description: 'Left Elevator Off (DesignSim dC6_damage case 5): bas, ddscale and ddinc increments; surfaces
    lost: left elevator segments; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_left_elevator_0
      terms:
      - coefficient: -0.00034288919865081306
        powers: {}
      - coefficient: -7.982609211282758
        powers: {alpha: 3}
      - coefficient: 0.05343750745932213
        powers: {alpha: 1}
      - coefficient: 87.95915615665574
        powers: {alpha: 4}
      - coefficient: -1.091593410640502
        powers: {alpha: 2}
      - coefficient: 185.29842496707496
        powers: {alpha: 6}
      - coefficient: -228.99264458574154
        powers: {alpha: 5}
      - coefficient: -0.2886242837889294
        powers: {beta: 2}
      - coefficient: 3.688304525066124
        powers: {beta: 4}
      - coefficient: -6841.833029360716
        powers: {alpha: 4, beta: 2}
      - coefficient: -4.794701416126191
        powers: {alpha: 1, beta: 2}
      - coefficient: 17406.747065395666
        powers: {alpha: 5, beta: 2}
      - coefficient: 88754.11511573139
        powers: {alpha: 4, beta: 4}
      - coefficient: 62.47560721367529
        powers: {alpha: 1, beta: 4}
      - coefficient: 179950.76863781593
        powers: {alpha: 6, beta: 4}
      - coefficient: 78.6902174547488
        powers: {alpha: 2, beta: 2}
      - coefficient: -13921.744043488918
        powers: {alpha: 6, beta: 2}
      - coefficient: 675.5018448347012
        powers: {alpha: 3, beta: 2}
      - coefficient: -225272.71883357628
        powers: {alpha: 5, beta: 4}
      - coefficient: -1006.066403796559
        powers: {alpha: 2, beta: 4}
      - coefficient: -8845.316835021747
        powers: {alpha: 3, beta: 4}
      - coefficient: 0.002871394561099271
        powers: {beta: 1}
      - coefficient: 0.19234174906587873
        powers: {alpha: 2, beta: 1}
      - coefficient: -0.02917741618450599
        powers: {beta: 3}
      - coefficient: -45.79746968883088
        powers: {alpha: 6, beta: 1}
      - coefficient: 2.7747010825334524
        powers: {alpha: 3, beta: 1}
      - coefficient: 58.16280287462436
        powers: {alpha: 5, beta: 1}
      - coefficient: -23.764094766559708
        powers: {alpha: 4, beta: 1}
      - coefficient: -0.028304212506782184
        powers: {alpha: 1, beta: 1}
      - coefficient: -0.032386760316813624
        powers: {alpha: 1, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CX_damage_left_elevator_1
      terms:
      - coefficient: 352818.97963416454
        powers: {alpha: 6, q_hat: 2}
      - coefficient: -508132.10287638387
        powers: {alpha: 5, q_hat: 2}
      - coefficient: 2061.3396382650394
        powers: {alpha: 6, q_hat: 1}
      - coefficient: 260.94741420317234
        powers: {alpha: 1, q_hat: 2}
      - coefficient: 1102.7574850022645
        powers: {alpha: 4, q_hat: 1}
      - coefficient: 249032.50789088162
        powers: {alpha: 4, q_hat: 2}
      - coefficient: -13.844228157088635
        powers: {alpha: 2, q_hat: 1}
      - coefficient: -2690.671210898618
        powers: {alpha: 5, q_hat: 1}
      - coefficient: -108.80156690282509
        powers: {alpha: 3, q_hat: 1}
      - coefficient: -42760.970141366386
        powers: {alpha: 3, q_hat: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CX_damage_left_elevator_2
      terms:
      - coefficient: 0.013844711285175832
        powers: {elevator: 2}
      - coefficient: -0.051087338069391225
        powers: {alpha: 1, elevator: 2}
      - coefficient: -5.078127819891622
        powers: {alpha: 2, elevator: 4}
      - coefficient: -0.11810378601423135
        powers: {alpha: 1, elevator: 1}
      - coefficient: -0.2614406299077962
        powers: {alpha: 2, elevator: 3}
      - coefficient: 0.007788839077378438
        powers: {elevator: 1}
      - coefficient: -0.26464530572014294
        powers: {alpha: 2, elevator: 1}
      - coefficient: 0.37489238977647427
        powers: {alpha: 1, elevator: 3}
      - coefficient: 0.15296623818668376
        powers: {elevator: 4}
      - coefficient: 0.06333021865876844
        powers: {beta: 1, elevator: 2}
      - coefficient: 0.2235518235231518
        powers: {alpha: 1, beta: 2, elevator: 1}
      - coefficient: 31.13152210765634
        powers: {alpha: 6, elevator: 1}
      - coefficient: 0.4539444875811122
        powers: {alpha: 1, beta: 1, elevator: 4}
      - coefficient: -68.57813694535682
        powers: {alpha: 6, elevator: 4}
      - coefficient: 0.30901233323794464
        powers: {alpha: 1, elevator: 4}
      - coefficient: 97.39503562652445
        powers: {alpha: 6, elevator: 2}
      - coefficient: 0.43804149959181865
        powers: {alpha: 2, elevator: 2}
      - coefficient: 0.00694630079378838
        powers: {beta: 1, elevator: 1}
      - coefficient: -92.9839420147483
        powers: {alpha: 5, elevator: 2}
      - coefficient: 34.131055424709785
        powers: {alpha: 4, elevator: 4}
      - coefficient: -38.31820041448486
        powers: {alpha: 5, elevator: 1}
      - coefficient: -0.146537956133865
        powers: {alpha: 2, beta: 1, elevator: 2}
      - coefficient: -0.3460157625005313
        powers: {beta: 1, elevator: 4}
      - coefficient: -0.08017091044544779
        powers: {beta: 1, elevator: 3}
      - coefficient: 0.013457905817994298
        powers: {elevator: 3}
      - coefficient: -4.235250302746535
        powers: {alpha: 4, beta: 2, elevator: 2}
      - coefficient: -3.0793067679001234
        powers: {alpha: 2, beta: 2, elevator: 3}
      - coefficient: 13.057965864314923
        powers: {alpha: 4, elevator: 1}
      - coefficient: 21.332453819331842
        powers: {alpha: 4, elevator: 2}
      - coefficient: 0.017178445333501827
        powers: {alpha: 1, beta: 1, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      scale: 1.0
      hold: rational
    CY:
    - kind: polynomial
      name: CY_damage_left_elevator_0
      terms:
      - coefficient: -5.915923203933667
        powers: {alpha: 6, beta: 1}
      - coefficient: 12.66094588146284
        powers: {alpha: 3, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    CZ:
    - kind: polynomial
      name: CZ_damage_left_elevator_0
      terms:
      - coefficient: 0.27864891169195866
        powers: {alpha: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CZ_damage_left_elevator_2
      terms:
      - coefficient: 0.1769979737933151
        powers: {elevator: 1}
      validity:
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation: {}
      scale: 1.0
      hold: tanh
    Cl:
    - kind: polynomial
      name: Cl_damage_left_elevator_0
      terms:
      - coefficient: -0.5099428481573068
        powers: {alpha: 4}
      - coefficient: -2.574015663690803
        powers: {alpha: 6, beta: 1}
      - coefficient: -5.089721762430678
        powers: {alpha: 5, beta: 2}
      - coefficient: -2.456964547071164
        powers: {alpha: 6}
      - coefficient: 2.150132034544152
        powers: {alpha: 5}
      - coefficient: 0.9558659164032782
        powers: {alpha: 5, beta: 1}
      - coefficient: 11.924432945930562
        powers: {alpha: 6, beta: 2}
      - coefficient: 6.594377429336628
        powers: {alpha: 6, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    Cm:
    - kind: polynomial
      name: Cm_damage_left_elevator_0
      terms:
      - coefficient: -11.637986345693218
        powers: {alpha: 5}
      - coefficient: -0.04105092783904931
        powers: {}
      - coefficient: 7.161235711030744
        powers: {alpha: 4}
      - coefficient: 0.13035753466300423
        powers: {alpha: 1}
      - coefficient: 0.08263790556676597
        powers: {beta: 1}
      - coefficient: -0.5851289339958661
        powers: {alpha: 2, beta: 1}
      - coefficient: 0.17600044476412963
        powers: {beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_damage_left_elevator_1
      terms:
      - coefficient: 7.005908530114779
        powers: {q_hat: 1}
      validity:
        q_hat: [-0.0075, 0.0075]
      saturation: {}
      scale: 1.0
      hold: tanh
    - kind: polynomial
      name: Cm_damage_left_elevator_2
      terms:
      - coefficient: 0.944400401715152
        powers: {elevator: 1}
      - coefficient: -0.6708438265995442
        powers: {elevator: 3}
      - coefficient: -0.5005378488842492
        powers: {beta: 2, elevator: 1}
      - coefficient: 0.6674336630971622
        powers: {elevator: 4}
      - coefficient: -1.5511886178069942
        powers: {alpha: 2, elevator: 1}
      - coefficient: 2.783304147681064
        powers: {alpha: 1, elevator: 4}
      - coefficient: -0.9972165504847073
        powers: {alpha: 1, elevator: 2}
      - coefficient: 6.7930546903083435
        powers: {alpha: 4, elevator: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      scale: 1.0
      hold: rational
    Cn:
    - kind: polynomial
      name: Cn_damage_left_elevator_0
      terms:
      - coefficient: -0.0022243226816780533
        powers: {}
      - coefficient: 0.027979890030410536
        powers: {alpha: 3}
      - coefficient: -2.080971790361505
        powers: {alpha: 4, beta: 2}
      - coefficient: 26.272847962300315
        powers: {alpha: 4, beta: 4}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
- name: left_stabilizer
  description: 'Left Stabilizer Off (DesignSim dC6_damage case 6): bas, ddscale and ddinc increments;
    surfaces lost: left elevator segments; mass/cg/inertia changes of DamageModels_T2.m not included'
  fraction: 0.0
  coefficients:
    CX:
    - kind: polynomial
      name: CX_damage_left_stabilizer_0
      terms:
      - coefficient: -0.00230907070926337
        powers: {}
      - coefficient: 2.205611758037429
        powers: {alpha: 3}
      - coefficient: 14.403791506183037
        powers: {alpha: 3, beta: 1}
      - coefficient: -0.15538837677616923
        powers: {beta: 2}
      - coefficient: 0.40870947682436637
        powers: {alpha: 1, beta: 2}
      - coefficient: 1.53716663954075
        powers: {beta: 4}
      - coefficient: -3.4695170509926077
        powers: {alpha: 1, beta: 4}
      - coefficient: -16.44047196819017
        powers: {alpha: 6}
      - coefficient: 0.00306923298514744
        powers: {alpha: 1}
      - coefficient: -0.15760621135626293
        powers: {alpha: 2}
      - coefficient: 1.7292488965500192
        powers: {alpha: 2, beta: 2}
      - coefficient: -155.23691339936752
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.47326830146348026
        powers: {alpha: 2, beta: 1}
      - coefficient: 1.775430493441484
        powers: {alpha: 1, beta: 3}
      - coefficient: 432.8254596986163
        powers: {alpha: 6, beta: 2}
      - coefficient: -221.94577774544123
        powers: {alpha: 3, beta: 3}
      - coefficient: -11.383573293607466
        powers: {alpha: 4}
      - coefficient: 23.21745541938644
        powers: {alpha: 5}
      - coefficient: 2189.1959854141473
        powers: {alpha: 6, beta: 3}
      - coefficient: -4.223343409472192
        powers: {alpha: 2, beta: 3}
      - coefficient: -0.14613576631739883
        powers: {alpha: 1, beta: 1}
      - coefficient: 216.3159536843159
        powers: {alpha: 5, beta: 1}
      - coefficient: -99.20342385678623
        powers: {alpha: 4, beta: 1}
      - coefficient: 0.003957252661414614
        powers: {beta: 1}
      - coefficient: -0.07649320774086035
        powers: {beta: 3}
      - coefficient: 280.0338095513213
        powers: {alpha: 4, beta: 2}
      - coefficient: -597.9279695236683
        powers: {alpha: 5, beta: 2}
      - coefficient: -48.20784149392053
        powers: {alpha: 3, beta: 2}
      - coefficient: 1437.2364123112027
        powers: {alpha: 4, beta: 3}
      - coefficient: -3076.7288635839413
        powers: {alpha: 5, beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CX_damage_left_stabilizer_1
      terms:
      - coefficient: 0.11171387915045194
        powers: {q_hat: 1}
      - coefficient: 890.282115487027
        powers: {alpha: 1, q_hat: 2}
      - coefficient: 11089.26971542754
        powers: {alpha: 6, q_hat: 1}
      - coefficient: 1.4257656523059474
        powers: {alpha: 1, q_hat: 1}
      - coefficient: 5162.637924360959
        powers: {alpha: 4, q_hat: 1}
      - coefficient: -121410.90063154855
        powers: {alpha: 3, q_hat: 2}
      - coefficient: -74.74453630536671
        powers: {alpha: 2, q_hat: 1}
      - coefficient: -13625.130118652596
        powers: {alpha: 5, q_hat: 1}
      - coefficient: -418.9080794778697
        powers: {alpha: 3, q_hat: 1}
      - coefficient: -3498.0632457626657
        powers: {alpha: 2, q_hat: 2}
      - coefficient: 1351664.5525023777
        powers: {alpha: 6, q_hat: 2}
      - coefficient: 823267.068851324
        powers: {alpha: 4, q_hat: 2}
      - coefficient: -1824881.5578023745
        powers: {alpha: 5, q_hat: 2}
      - coefficient: 427078.09741615737
        powers: {alpha: 2, q_hat: 3}
      - coefficient: -7435098.183897703
        powers: {alpha: 4, q_hat: 3}
      - coefficient: -752.6071335331598
        powers: {q_hat: 3}
      - coefficient: -54451753.798479296
        powers: {alpha: 6, q_hat: 3}
      - coefficient: 48713739.67637628
        powers: {alpha: 5, q_hat: 3}
      - coefficient: 23083324654.49159
        powers: {alpha: 1, q_hat: 6}
      - coefficient: 2544540659.531203
        powers: {alpha: 6, q_hat: 5}
      - coefficient: 51310.20518565888
        powers: {alpha: 1, q_hat: 3}
      - coefficient: -2650804.8055563434
        powers: {alpha: 3, q_hat: 3}
      - coefficient: -65185.1621195483
        powers: {q_hat: 4}
      - coefficient: 537210503630.04065
        powers: {alpha: 2, q_hat: 6}
      - coefficient: -1662093693811.6985
        powers: {alpha: 3, q_hat: 6}
      - coefficient: -74949520812285.28
        powers: {alpha: 6, q_hat: 6}
      - coefficient: 72468461636816.66
        powers: {alpha: 5, q_hat: 6}
      - coefficient: -722128117.365944
        powers: {alpha: 1, q_hat: 5}
      - coefficient: 6519189365608.101
        powers: {alpha: 1, q_hat: 7}
      - coefficient: -16446425665130.287
        powers: {alpha: 4, q_hat: 6}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CX_damage_left_stabilizer_2
      terms:
      - coefficient: 0.013844711285175832
        powers: {elevator: 2}
      - coefficient: -0.051087338069391225
        powers: {alpha: 1, elevator: 2}
      - coefficient: -5.078127819891622
        powers: {alpha: 2, elevator: 4}
      - coefficient: -0.11810378601423135
        powers: {alpha: 1, elevator: 1}
      - coefficient: -0.2614406299077962
        powers: {alpha: 2, elevator: 3}
      - coefficient: 0.007788839077378438
        powers: {elevator: 1}
      - coefficient: -0.26464530572014294
        powers: {alpha: 2, elevator: 1}
      - coefficient: 0.37489238977647427
        powers: {alpha: 1, elevator: 3}
      - coefficient: 0.15296623818668376
        powers: {elevator: 4}
      - coefficient: 0.06333021865876844
        powers: {beta: 1, elevator: 2}
      - coefficient: 0.2235518235231518
        powers: {alpha: 1, beta: 2, elevator: 1}
      - coefficient: 31.13152210765634
        powers: {alpha: 6, elevator: 1}
      - coefficient: 0.4539444875811122
        powers: {alpha: 1, beta: 1, elevator: 4}
      - coefficient: -68.57813694535682
        powers: {alpha: 6, elevator: 4}
      - coefficient: 0.30901233323794464
        powers: {alpha: 1, elevator: 4}
      - coefficient: 97.39503562652445
        powers: {alpha: 6, elevator: 2}
      - coefficient: 0.43804149959181865
        powers: {alpha: 2, elevator: 2}
      - coefficient: 0.00694630079378838
        powers: {beta: 1, elevator: 1}
      - coefficient: -92.9839420147483
        powers: {alpha: 5, elevator: 2}
      - coefficient: 34.131055424709785
        powers: {alpha: 4, elevator: 4}
      - coefficient: -38.31820041448486
        powers: {alpha: 5, elevator: 1}
      - coefficient: -0.146537956133865
        powers: {alpha: 2, beta: 1, elevator: 2}
      - coefficient: -0.3460157625005313
        powers: {beta: 1, elevator: 4}
      - coefficient: -0.08017091044544779
        powers: {beta: 1, elevator: 3}
      - coefficient: 0.013457905817994298
        powers: {elevator: 3}
      - coefficient: -4.235250302746535
        powers: {alpha: 4, beta: 2, elevator: 2}
      - coefficient: -3.0793067679001234
        powers: {alpha: 2, beta: 2, elevator: 3}
      - coefficient: 13.057965864314923
        powers: {alpha: 4, elevator: 1}
      - coefficient: 21.332453819331842
        powers: {alpha: 4, elevator: 2}
      - coefficient: 0.017178445333501827
        powers: {alpha: 1, beta: 1, elevator: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      scale: 1.0
      hold: rational
    CY:
    - kind: polynomial
      name: CY_damage_left_stabilizer_0
      terms:
      - coefficient: 0.021182005892501434
        powers: {alpha: 1}
      - coefficient: -0.0043974603528430046
        powers: {}
      - coefficient: 0.3398875430450153
        powers: {beta: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    CZ:
    - kind: polynomial
      name: CZ_damage_left_stabilizer_0
      terms:
      - coefficient: 0.1311432974385691
        powers: {alpha: 2}
      - coefficient: -0.03459958769312936
        powers: {}
      - coefficient: 0.25666710502035517
        powers: {alpha: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: CZ_damage_left_stabilizer_1
      terms:
      - coefficient: 6.056186876673446
        powers: {q_hat: 1}
      validity:
        q_hat: [-0.0075, 0.0075]
      saturation: {}
      scale: 1.0
      hold: tanh
    - kind: polynomial
      name: CZ_damage_left_stabilizer_2
      terms:
      - coefficient: 0.1769979737933151
        powers: {elevator: 1}
      validity:
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation: {}
      scale: 1.0
      hold: tanh
    Cl:
    - kind: polynomial
      name: Cl_damage_left_stabilizer_0
      terms:
      - coefficient: -0.018461580713018268
        powers: {alpha: 1}
      - coefficient: 0.00037388908967345505
        powers: {}
      - coefficient: 5.832980122113597
        powers: {alpha: 3, beta: 2}
      - coefficient: -12.565816142066446
        powers: {alpha: 3, beta: 4}
      - coefficient: 0.049282080545870806
        powers: {alpha: 2}
      - coefficient: -2.5082479329272744
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.11343210735546758
        powers: {alpha: 2, beta: 1}
      - coefficient: 1.1938966532339153
        powers: {alpha: 5}
      - coefficient: -0.7870820146417159
        powers: {alpha: 4}
      - coefficient: 0.020613850192043245
        powers: {beta: 2}
      - coefficient: 31.901831166716004
        powers: {alpha: 6, beta: 3}
      - coefficient: -1.4182803494181149
        powers: {alpha: 2, beta: 3}
      - coefficient: -1.6662591016741695
        powers: {alpha: 2, beta: 2}
      - coefficient: -12.634082137604372
        powers: {alpha: 6, beta: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    Cm:
    - kind: polynomial
      name: Cm_damage_left_stabilizer_0
      terms:
      - coefficient: -2.2548656071895934
        powers: {alpha: 2}
      - coefficient: -0.15325251426930064
        powers: {}
      - coefficient: 1.3934789574848945
        powers: {alpha: 1}
      - coefficient: 494.6416002679086
        powers: {alpha: 6}
      - coefficient: 2.4478352543660202
        powers: {beta: 3}
      - coefficient: -0.9830677864865754
        powers: {alpha: 1, beta: 1}
      - coefficient: 0.26892847086173266
        powers: {beta: 1}
      - coefficient: -30.539924750764367
        powers: {alpha: 3}
      - coefficient: 0.4360120137119308
        powers: {beta: 2}
      - coefficient: 630.1093482417127
        powers: {alpha: 3, beta: 2}
      - coefficient: -1469.2788381990922
        powers: {alpha: 6, beta: 1}
      - coefficient: -652.040427592846
        powers: {alpha: 5}
      - coefficient: 271.0341666041844
        powers: {alpha: 4}
      - coefficient: -11058.5960031533
        powers: {alpha: 6, beta: 2}
      - coefficient: 85.36770745070338
        powers: {alpha: 2, beta: 2}
      - coefficient: 6.2187538662180755
        powers: {alpha: 2, beta: 1}
      - coefficient: 1511.8531493581766
        powers: {alpha: 5, beta: 1}
      - coefficient: -227.6333691265813
        powers: {alpha: 2, beta: 4}
      - coefficient: 14478.4325951002
        powers: {alpha: 5, beta: 2}
      - coefficient: 24365.07571565518
        powers: {alpha: 6, beta: 3}
      - coefficient: -8.891380345483862
        powers: {alpha: 1, beta: 2}
      - coefficient: -6024.365756085759
        powers: {alpha: 4, beta: 2}
      - coefficient: -28660.68114277083
        powers: {alpha: 5, beta: 3}
      - coefficient: 10699.315204828821
        powers: {alpha: 4, beta: 3}
      - coefficient: -117.07565543486227
        powers: {alpha: 2, beta: 3}
      - coefficient: -413.3759677789566
        powers: {alpha: 4, beta: 1}
      - coefficient: 14.757450447065148
        powers: {alpha: 1, beta: 3}
      - coefficient: -1048.6427772225004
        powers: {alpha: 3, beta: 3}
      - coefficient: 3.2650096105616693
        powers: {beta: 4}
      - coefficient: 461.24721522251275
        powers: {alpha: 3, beta: 4}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_damage_left_stabilizer_1
      terms:
      - coefficient: 25.053070535605187
        powers: {q_hat: 1}
      - coefficient: 24724894.244959503
        powers: {alpha: 1, q_hat: 4}
      - coefficient: -242047527.29115146
        powers: {alpha: 4, q_hat: 4}
      - coefficient: -8237792.230673761
        powers: {alpha: 6, q_hat: 2}
      - coefficient: 30196.215623931137
        powers: {alpha: 2, q_hat: 2}
      - coefficient: 8588794.856537487
        powers: {alpha: 5, q_hat: 2}
      - coefficient: -2349847.6652102806
        powers: {alpha: 4, q_hat: 2}
      - coefficient: -172.47552971671317
        powers: {alpha: 2, q_hat: 1}
      - coefficient: 26149.025091401018
        powers: {alpha: 6, q_hat: 1}
      - coefficient: -1348.6091321555168
        powers: {alpha: 3, q_hat: 1}
      - coefficient: -34044.142105711966
        powers: {alpha: 5, q_hat: 1}
      - coefficient: 13757.91915945433
        powers: {alpha: 4, q_hat: 1}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        q_hat: [-0.0075, 0.0075]
      scale: 1.0
      hold: rational
    - kind: polynomial
      name: Cm_damage_left_stabilizer_2
      terms:
      - coefficient: 0.944400401715152
        powers: {elevator: 1}
      - coefficient: -0.6708438265995442
        powers: {elevator: 3}
      - coefficient: -0.5005378488842492
        powers: {beta: 2, elevator: 1}
      - coefficient: 0.6674336630971622
        powers: {elevator: 4}
      - coefficient: -1.5511886178069942
        powers: {alpha: 2, elevator: 1}
      - coefficient: 2.783304147681064
        powers: {alpha: 1, elevator: 4}
      - coefficient: -0.9972165504847073
        powers: {alpha: 1, elevator: 2}
      - coefficient: 6.7930546903083435
        powers: {alpha: 4, elevator: 3}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
        elevator: [-0.5235987755982988, 0.3490658503988659]
      scale: 1.0
      hold: rational
    Cn:
    - kind: polynomial
      name: Cn_damage_left_stabilizer_0
      terms:
      - coefficient: -0.007993824616610405
        powers: {alpha: 1}
      - coefficient: 0.0015980767704737802
        powers: {}
      - coefficient: 0.14659437543239634
        powers: {alpha: 4}
      - coefficient: -0.1723408491589487
        powers: {beta: 3}
      - coefficient: -0.0211952032762597
        powers: {beta: 2}
      - coefficient: 0.013588332220947855
        powers: {alpha: 1, beta: 1}
      - coefficient: -0.04046314300007417
        powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
