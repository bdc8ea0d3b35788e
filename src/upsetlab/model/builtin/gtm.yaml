# NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF (surface increments as ramps between the table breakpoints, compact blend weights), alpha -5..85 deg, beta +-45 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py gtm   (about 24 s)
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
#   budgets (%): CX.static 0.8, CZ.static 0.15, Cm.static 0.12, CY.static 0.5, Cl.static 0.5,
#   Cn.static 0.5, CX.q_hat 0.5, CZ.q_hat 0.3, Cm.q_hat 0.3, Cm.elevator-10 0.6, Cm.elevator+10
#   0.6, CZ.elevator-10 0.25, CZ.elevator+10 0.3, CZ.elevator-20 0.25, CZ.elevator-30 0.25,
#   Cm.elevator-20 0.2, Cm.elevator-30 0.2, CZ.aileron+-10 0.35, CZ.aileron+-20 0.8,
#   Cm.aileron+-10 0.6, Cm.aileron+-20 1, Cl.aileron+-10 1, Cl.aileron+-20 1.5, CZ.rudder+-10 0.6,
#   Cm.rudder+-10 0.8, Cn.rudder+-10 1.5, Cn.rudder+-30 1.5, Cn.aileron+-10 1.5, Cn.aileron+-20
#   1.5, Cl.p_hat 0.6, Cl.r_hat 1, Cn.p_hat 1, Cn.r_hat 1, CY.p_hat 1, CY.r_hat 1, CX.elevator 2,
#   CZ.elevator 1, Cm.elevator 1.2, CX.aileron 1.5, CX.rudder 1.5, CY.aileron 1.5, CY.rudder 1.5,
#   CZ.aileron 3, CZ.rudder 1, Cl.aileron 1.5, Cl.rudder 1.5, Cm.aileron 3, Cm.rudder 1,
#   Cn.aileron 1.5, Cn.rudder 3.5; piece caps: Cn.aileron 16, Cn.rudder 20, CY.rudder 14,
#   CX.elevator 14, CX.aileron 16, CX.rudder 16, CY.aileron 14, Cl.rudder 14, Cl.aileron 22,
#   Cm.elevator 22, CZ.elevator 22, Cm.rudder 14, CZ.rudder 14; below alpha 33 deg, of the corner
#   budget: CY.aileron 0.3, Cn.rudder 0.7, Cl.aileron 0.25; always blended in alpha: Cn
# Validity box (rad; rates non-dimensional): alpha [-0.08727, 1.484], beta [-0.7854, 0.7854], p_hat [-0.107, 0.107], q_hat [-0.0075, 0.0075], r_hat [-0.112, 0.112], elevator [-0.5236, 0.3491], aileron [-0.3491, 0.3491], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 2.60 %, 1311 terms, cond 391  (static:b140, elevator-30:b126, elevator-20:b115, elevator-10:b59, elevator+10:b34, elevator+20:b40, aileron+-10:b211, aileron+-20:b229, rudder+-10:b128, rudder+-30:b148, q_hat:b81)
#   CY: 2.19 %, 952 terms, cond 635  (static:b59, aileron+-10:b275, aileron+-20:b270, rudder+-10:b132, rudder+-30:b142, p_hat:b33, r_hat:b41)
#   CZ: 0.82 %, 1562 terms, cond 84  (static:b173, elevator-30:b254, elevator-20:b262, elevator-10:b127, elevator+10:b124, elevator+20:p9, aileron+-10:b206, aileron+-20:b151, rudder+-10:b124, rudder+-30:b74, q_hat:b58)
#   Cl: 2.00 %, 1390 terms, cond 455  (static:b96, aileron+-10:b432, aileron+-20:b413, rudder+-10:b136, rudder+-30:b101, p_hat:b106, r_hat:b106)
#   Cm: 1.10 %, 2167 terms, cond 118  (static:b316, elevator-30:b286, elevator-20:b286, elevator-10:b130, elevator+10:b152, elevator+20:b110, aileron+-10:b240, aileron+-20:b222, rudder+-10:b187, rudder+-30:b174, q_hat:b64)
#   Cn: 2.15 %, 1431 terms, cond 1523  (static:b125, aileron+-10:b274, aileron+-20:b293, rudder+-10:b234, rudder+-30:b274, p_hat:b116, r_hat:b115)
# Damage increments (fraction parameter damage.<name>), identified over alpha -5..30 deg, beta +-15 deg (inputs held there); rms error of each
# case's total increment there, % of the rms coefficient (its share):
#   rudder: CX 2.95 (16.5), CY 5.58 (43.3), CZ 0.98 (1.0), Cl 2.60 (20.4), Cm 1.46 (4.5), Cn 3.07 (80.7)
#   vertical_tail: CX 2.61 (21.6), CY 2.33 (62.4), CZ 1.38 (1.4), Cl 2.38 (31.8), Cm 1.85 (5.6), Cn 3.36 (119.9)
#   left_outboard_flap: CX 2.85 (12.8), CY 1.52 (2.4), CZ 1.43 (5.8), Cl 2.13 (35.8), Cm 1.41 (5.8), Cn 1.74 (4.4)
#   left_wingtip: CX 5.15 (19.3), CY 2.00 (5.8), CZ 1.44 (6.0), Cl 3.39 (60.5), Cm 2.20 (9.3), Cn 2.02 (3.2)
#   left_elevator: CX 14.92 (22.0), CY 1.09 (1.6), CZ 1.85 (5.7), Cl 1.42 (3.6), Cm 2.04 (37.7), Cn 1.29 (4.2)
#   left_stabilizer: CX 4.47 (17.4), CY 1.17 (2.7), CZ 1.99 (9.0), Cl 1.46 (13.0), Cm 2.11 (57.9), Cn 1.55 (7.0)
#   (842 terms in all damage increments)
# Trims vs the tables (38 of 40 cases trimmed on both, level/climb/turn 56-120 ft/s): max |d alpha| 0.11 deg, thrust 1.9 %,
#   elevator 0.84 deg; eigenvalue error |dl|/(|l|+0.05) median 2.7 %, 90th percentile 12.5 %.
# Level branch in V from 100 ft/s (tables / model): thrust limit 73.08 / 73.11 ft/s; end 50.94 / 53.82 ft/s
# Total 8813 terms. Mass, geometry, effectors and engines as in the reference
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.07904395043200697
          powers: {elevator: 1}
        - coefficient: -0.2450834358230733
          powers: {beta: 4, elevator: 1}
        - coefficient: -16.390012909076226
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 3.5361289337005077
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.00617932027707391
          powers: {beta: 1, elevator: 1}
      - - coefficient: 0.0819895131444043
          powers: {elevator: 1}
        - coefficient: -0.6726467627872131
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 1.0491525176499343
          powers: {alpha: 2, elevator: 1}
        - coefficient: -5.886255080928732
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.1744429363109655
          powers: {beta: 6, elevator: 1}
        - coefficient: 29.557325372157994
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -0.02215533195517089
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.6228065118373679
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.08958726844670403
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.03790829108011962
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.754414092254691
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: 0.04572935150963091
          powers: {elevator: 1}
        - coefficient: -0.458624004937352
          powers: {alpha: 1, elevator: 1}
        - coefficient: -6.431891851186748
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 70.88623600696177
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.10405196114833032
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.8805437960389547
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.08951621555795437
          powers: {beta: 5, elevator: 1}
        - coefficient: 3.2839201414918526
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 3.4602790375583723
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.3955388888715876
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.06488750237157771
          powers: {beta: 4, elevator: 1}
        - coefficient: -13.308891925873027
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.010012129168423457
          powers: {beta: 3, elevator: 1}
      - - coefficient: 0.04382508352167129
          powers: {elevator: 1}
        - coefficient: -2.1857817464054454
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.02393330530891302
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.15237811077635968
          powers: {beta: 6, elevator: 1}
        - coefficient: 0.010230240153759411
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.5937517018767526
          powers: {alpha: 2, elevator: 1}
        - coefficient: 80.26934400053577
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.2395258278634198
          powers: {alpha: 1, beta: 3, elevator: 1}
      - - coefficient: 0.06066608266747824
          powers: {elevator: 1}
        - coefficient: 0.04252234114501239
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.01783886210625
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 31.64135028330572
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.3603027760416386
          powers: {alpha: 2, elevator: 1}
        - coefficient: 6.681883277593153
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -21.313717709550357
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.459790171828758
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.0294462783489402
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 0.06160103194231368
          powers: {elevator: 1}
        - coefficient: -5.588794791612825
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2.940091501671777
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.20484272306003848
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.042179014973771356
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.08864671755813794
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.8996626881563368
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.1716512891784766
          powers: {beta: 2, elevator: 1}
      - - coefficient: 0.08123121203805671
          powers: {elevator: 1}
        - coefficient: -4.073115203418569
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -3.609658815027946
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 4.611875960486957
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.044604102082405374
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.09666205403502444
          powers: {beta: 3, elevator: 1}
        - coefficient: -1.2828688108368616
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.18597452905337775
          powers: {beta: 2, elevator: 1}
      - - coefficient: 0.08115153249750787
          powers: {elevator: 1}
        - coefficient: 54.97739018723248
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.20684231486959434
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.09411610149148433
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.7905332239922036
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.030591927715209164
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.06721823789031361
          powers: {beta: 3, elevator: 1}
        - coefficient: 1.8720217918255309
          powers: {alpha: 2, elevator: 1}
        - coefficient: 5.43170794204685
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.09347190939711549
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.3542458056033494
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.373589649256926
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -209.0990689623684
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -1.730854750183217
          powers: {beta: 4, elevator: 1}
      - - coefficient: -4.728452170547157
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.09298570029387516
          powers: {elevator: 1}
        - coefficient: -5.5101649328673155
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.1241564388602276
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.5192779562215466
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.305474479391137
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.2287418728160973
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -12.914766464051109
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.09902288434843794
          powers: {elevator: 1}
        - coefficient: -2.3996949159028436
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.6827246979329382
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.9018278873447376
          powers: {beta: 4, elevator: 1}
        - coefficient: -28.743168481977037
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.1575381767434785
          powers: {alpha: 1, elevator: 1}
        - coefficient: 45.52710652983649
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: 0.3341772336590063
          powers: {beta: 6, elevator: 1}
        - coefficient: 0.09878145379258003
          powers: {elevator: 1}
        - coefficient: 168.0642451291824
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.467172556802682
          powers: {alpha: 2, elevator: 1}
        - coefficient: 46.634014839464584
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.2630304152701039
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.2135034894830029
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 16.207668581650676
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -3.3599954343996665
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.7590275314865509
          powers: {beta: 2, elevator: 1}
        - coefficient: -26.87359603451841
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.04458793930061101
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.1685433207370748
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.35794853918116604
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 0.2840520133434103
          powers: {elevator: 1}
        - coefficient: -2.573962908849615
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.5856482803110663
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.294001388113881
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -1.4877623630469057
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 7.963355901428967
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.10171316578589765
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.11261294982081259
          powers: {beta: 5, elevator: 1}
        - coefficient: -73.35738077595586
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -17.62782392564715
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.20526651507636787
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.5239497314297014
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -8.5167478417795
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 150.12884733616232
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 0.5630616319590503
          powers: {elevator: 1}
        - coefficient: -2.3570627923978096
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.670490813765703
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.1748240308386132
          powers: {beta: 5, elevator: 1}
        - coefficient: 25.90743643515702
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 2.2477666845759114
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -8.656098252730576
          powers: {alpha: 2, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.03443694817011765
          powers: {elevator: 1}
        - coefficient: -0.22159559227123946
          powers: {alpha: 1, elevator: 1}
        - coefficient: 22.388377453366417
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.6299478199683983
          powers: {beta: 6, elevator: 1}
        - coefficient: -8.91534228123261
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 1.8078465474906453
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.008973900904342956
          powers: {beta: 1, elevator: 1}
      - - coefficient: -0.05971581664173817
          powers: {elevator: 1}
        - coefficient: 0.5671481063473663
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.827115521628011
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.3878411637878763
          powers: {beta: 4, elevator: 1}
        - coefficient: -16.81247993763879
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -2.5965196903863035
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.014567926763901139
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.13402003595755177
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.033339522292065916
          powers: {elevator: 1}
        - coefficient: 0.2683623158276534
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.7799130139180221
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -79.38560762444109
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.07816447351318576
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.6483883877956715
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.16589617732340936
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.2551410520517974
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: 5.633196153357915
          powers: {alpha: 2, elevator: 1}
        - coefficient: 16.170312791037162
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 5.2816380975806165
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.025428187573397133
          powers: {elevator: 1}
        - coefficient: -0.5102749402358134
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.11558755172418292
          powers: {beta: 2, elevator: 1}
        - coefficient: -45.37249811917062
          powers: {alpha: 3, elevator: 1}
        - coefficient: -95.06260665707843
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -0.08524349251130832
          powers: {elevator: 1}
        - coefficient: 0.9645677788985232
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.160344514334778
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.025584013172258377
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.76735108684698
          powers: {alpha: 2, elevator: 1}
        - coefficient: -37.42301914063285
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.4453555853661983
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -2.4276805685205165
          powers: {alpha: 2, beta: 1, elevator: 1}
      - - coefficient: -0.09213272017258878
          powers: {elevator: 1}
        - coefficient: 1.8143243464057996
          powers: {beta: 4, elevator: 1}
        - coefficient: 7.951696260686907
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.33931503914889116
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.19978420955954945
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.634439316981444
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.014454548463237323
          powers: {beta: 1, elevator: 1}
      - - coefficient: 7.587074837777811
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.1190226497057852
          powers: {elevator: 1}
        - coefficient: 7.497138240615682
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 2.9579599975057995
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.31348955898918934
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.3952663542121374
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.051691890423767296
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.11587499345307188
          powers: {beta: 3, elevator: 1}
      - - coefficient: -22.378259801586275
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.1086223987861807
          powers: {elevator: 1}
        - coefficient: 7.433265526405925
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 3.8815327123844834
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.7215964393626202
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.309684101630858
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 2.430700918889087
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -67.17227458181677
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.11779297348626723
          powers: {elevator: 1}
        - coefficient: 10.002873063795157
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.08209231852436093
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.936873679142158
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.0021785938665606
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.08746050890054745
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.1324337478051951
          powers: {elevator: 1}
        - coefficient: 4.96605817339424
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 64.34282231355112
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.4307572489408855
          powers: {alpha: 2, elevator: 1}
        - coefficient: 5.881686639335107
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.22943362248415
          powers: {beta: 2, elevator: 1}
        - coefficient: -48.53438153651709
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: -0.5133429188057642
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.1783340724822534
          powers: {elevator: 1}
        - coefficient: -0.7612553588371408
          powers: {alpha: 1, elevator: 1}
        - coefficient: -7.529233214550836
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.1634124160787315
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 6.4940010504238685
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.2565450858455007
          powers: {beta: 2, elevator: 1}
        - coefficient: -25.796142338380857
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1.2418035241182446
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 68.01296629161841
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.07415906538126686
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.7318272867630761
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -43.67408083605621
          powers: {alpha: 3, elevator: 1}
        - coefficient: 150.4348220322074
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -235.26673640470358
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -0.5733961431280137
          powers: {elevator: 1}
        - coefficient: -3.8773635070465082
          powers: {alpha: 1, elevator: 1}
        - coefficient: 5.107236742417806
          powers: {beta: 4, elevator: 1}
        - coefficient: 5.2347053521911695
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -17.485176630477802
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.821085189551309
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.22070763164809562
          powers: {beta: 5, elevator: 1}
        - coefficient: 29.729105343079542
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -43.74730476532995
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -22.54496716592514
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.9385305747246026
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -138.57942369235377
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 51.15866450367681
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -1.256620372260337
          powers: {elevator: 1}
        - coefficient: 4.972923022175881
          powers: {beta: 4, elevator: 1}
        - coefficient: -3.9366757148792213
          powers: {alpha: 1, elevator: 1}
        - coefficient: 238.57194867063723
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 0.37738866478753935
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.4648192753640578
          powers: {beta: 2, elevator: 1}
        - coefficient: 69.24191565856566
          powers: {alpha: 3, elevator: 1}
        - coefficient: 30.44976420508703
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.95749178359728
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.619611588339967
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.26955486636339204
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -52.1856465373308
          powers: {alpha: 2, beta: 2, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.08498545115977167
          powers: {elevator: 1}
        - coefficient: 0.4365218093685297
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.44088848028873756
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.02597724514968428
          powers: {elevator: 1}
        - coefficient: -1.3752884547619117
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 0.32378112887768684
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.9474848173248254
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -16.97092523386282
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.015280659120553286
          powers: {elevator: 1}
      - - coefficient: 0.042769053217040484
          powers: {elevator: 1}
        - coefficient: -0.19654852845282628
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.5344417562638034
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.8281073132809316
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 0.09841272754490872
          powers: {elevator: 1}
        - coefficient: -0.4872939334103841
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.156191550436819
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.10929740570154516
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.10315264151020127
          powers: {elevator: 1}
        - coefficient: -0.5597395721263216
          powers: {beta: 4, elevator: 1}
        - coefficient: -6.539090054707108
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.41887119386730587
          powers: {beta: 2, elevator: 1}
      - - coefficient: -1.5275248046226486
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.10555312956365202
          powers: {elevator: 1}
        - coefficient: -0.18357426347494912
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.813298839455007
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -4.136485476278219
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.09304492132102532
          powers: {elevator: 1}
        - coefficient: -2.05056901101013
          powers: {beta: 4, elevator: 1}
      - - coefficient: 0.14685308394493876
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.10566351196126351
          powers: {elevator: 1}
        - coefficient: -2.338265202846225
          powers: {beta: 4, elevator: 1}
        - coefficient: -5.274510501117931
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.22301035306223826
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.11508422620858162
          powers: {elevator: 1}
        - coefficient: -3.0272891759157927
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.20132849415054432
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.282837750385211
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -17.974378696564383
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 0.17239515006328948
          powers: {elevator: 1}
        - coefficient: 0.7131646581384012
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.8290297732592573
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.9710515092142504
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.910426687294851
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 4.342009145336193
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 1.124037821254669
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.39806497345617603
          powers: {elevator: 1}
        - coefficient: 2.2835349952945103
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.386961326198435
          powers: {beta: 4, elevator: 1}
        - coefficient: 7.6086894464615
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.6290286639279015
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.21125178016929835
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.6962235174619664
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.579147940580005
          powers: {beta: 2, elevator: 1}
      - - coefficient: 0.8558091658358413
          powers: {elevator: 1}
        - coefficient: -2.0928631326186
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.2258850050484096
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.9496234252007072
          powers: {beta: 2, elevator: 1}
        - coefficient: -42.84711602167771
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.3585167117171283
          powers: {beta: 5, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.06045179624990334
          powers: {elevator: 1}
        - coefficient: -0.17965841312197983
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.0637023278432103
          powers: {elevator: 1}
        - coefficient: -0.3136983049463756
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.06080595092629896
          powers: {elevator: 1}
        - coefficient: -0.20939945488972744
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.3646967025649839
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.041585926959830405
          powers: {elevator: 1}
        - coefficient: 2.839104022087719
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.06159850158968613
          powers: {elevator: 1}
        - coefficient: 1.249601580268986
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.29367876495757356
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.050291721637485846
          powers: {elevator: 1}
        - coefficient: 0.8385944269517577
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.04588142557332493
          powers: {elevator: 1}
        - coefficient: 0.5227241687238661
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.10056413365476423
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.03290049477456895
          powers: {elevator: 1}
        - coefficient: 0.5147594665726324
          powers: {beta: 4, elevator: 1}
      - - coefficient: 0.4472994273535774
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.019785194005699468
          powers: {elevator: 1}
        - coefficient: -1.3774807924614727
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 0.1069847094491128
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.47432512898093
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.01900815095701514
          powers: {elevator: 1}
      - - coefficient: -0.09807397971391779
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.5215932168801605
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.2573778073300179
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.6181443376309704
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.027798300571826164
          powers: {elevator: 1}
        - coefficient: -0.16084360706436457
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.043278860822867145
          powers: {elevator: 1}
        - coefficient: -0.3347566130330692
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.9030829842462865
          powers: {alpha: 1, beta: 2, elevator: 1}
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
      name: CX_elevator+20
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.08259475466729545
          powers: {elevator: 1}
        - coefficient: 0.24946740221688102
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.29915834246231515
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: -0.0627201906973478
          powers: {elevator: 1}
        - coefficient: 0.20627798319995785
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.4896930931413235
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.04408749977468359
          powers: {elevator: 1}
        - coefficient: 0.058025554771840994
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.207542612739273
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.01923523920209147
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.04833702294969892
          powers: {elevator: 1}
        - coefficient: -0.17621323076967418
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.05859497773932735
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.06883673735956852
          powers: {elevator: 1}
        - coefficient: -0.2295531464219687
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.9957949113210979
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.2144985197977341
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.06630083203156559
          powers: {elevator: 1}
        - coefficient: -0.5031421954244157
          powers: {beta: 6, elevator: 1}
      - - coefficient: -0.06886502735401744
          powers: {elevator: 1}
        - coefficient: -0.6232436185268264
          powers: {beta: 6, elevator: 1}
      - - coefficient: -0.0614991149257943
          powers: {elevator: 1}
        - coefficient: -0.6781945592557843
          powers: {beta: 6, elevator: 1}
      - - coefficient: -0.057323512508943006
          powers: {elevator: 1}
        - coefficient: -0.32327300457113617
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.4562250902119434
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.06792572564248511
          powers: {elevator: 1}
        - coefficient: 3.0436432571970524
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.059865950539399033
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.07542667712493445
          powers: {elevator: 1}
        - coefficient: 1.0524736567771875
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.23222309705665595
          powers: {beta: 6, elevator: 1}
      - - coefficient: -0.07007084077907892
          powers: {elevator: 1}
        - coefficient: 0.31572822479415685
          powers: {beta: 6, elevator: 1}
        - coefficient: 0.07990332008188436
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.0005618963055904
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -0.7336075039208729
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.05677693690236325
          powers: {elevator: 1}
        - coefficient: -0.16425546983760567
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.034626883431257194
          powers: {alpha: 1, elevator: 1}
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
      name: CX_aileron+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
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
      - - coefficient: 0.03196814958528124
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.015028016809714951
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 250.3793246379997
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -2.0175061781016574
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.07295461905500765
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.14910690094251067
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.8262524805022686
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.07804096418440466
          powers: {beta: 1, aileron: 1}
        - coefficient: -61.587716126067896
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.5760846127332964
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 0.21702266296257403
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.770552555259483
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.7164392238609664
          powers: {alpha: 1, beta: 1, aileron: 1}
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
      name: CX_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 8.321464480554022
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.5082458155457132
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.015172880422833336
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.011453631194990833
          powers: {aileron: 1}
      - - coefficient: 0.0707202625722889
          powers: {aileron: 1}
        - coefficient: 18.5147742278455
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.8936714548718401
          powers: {alpha: 1, aileron: 1}
        - coefficient: -27.950861975366568
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.33461299372032466
          powers: {beta: 6, aileron: 1}
        - coefficient: -5.176759115578076
          powers: {alpha: 2, aileron: 1}
        - coefficient: -19.70307971221195
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: 0.10050550880885394
          powers: {aileron: 1}
        - coefficient: -0.6808419550508239
          powers: {alpha: 1, aileron: 1}
        - coefficient: -48.878348533170765
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.5031069672466281
          powers: {beta: 2, aileron: 1}
        - coefficient: 62.79548009932818
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 297.9572809833209
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.5976211678009066
          powers: {beta: 4, aileron: 1}
        - coefficient: -7.599778382220414
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.04028194057125701
          powers: {aileron: 1}
        - coefficient: -0.562212763271702
          powers: {beta: 2, aileron: 1}
        - coefficient: 107.72830098530127
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.9851180166332361
          powers: {alpha: 3, aileron: 1}
        - coefficient: -4.569777459013144
          powers: {alpha: 2, aileron: 1}
        - coefficient: 4.688303724092513
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -8.893407136758379
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.8531106833424212
          powers: {beta: 4, aileron: 1}
        - coefficient: -174.62452201510968
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.024347246500726404
          powers: {aileron: 1}
        - coefficient: -0.28314668253997777
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.12707511940946295
          powers: {alpha: 1, aileron: 1}
        - coefficient: 4.682422167638295
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -8.78481318948814
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.2117330903894748
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.004789402197858809
          powers: {aileron: 1}
        - coefficient: -0.8035999696987072
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.3577170798345264
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.046908130860044375
          powers: {aileron: 1}
        - coefficient: 0.6171348670079653
          powers: {alpha: 2, aileron: 1}
        - coefficient: 5.144609060738655
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 13.992643547883977
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.08432759322478096
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.0664290045121088
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.5366083598399823
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.03180293017212968
          powers: {aileron: 1}
        - coefficient: -0.2724679555459273
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.6800331837328897
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.3651299667086848
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.4766548297797196
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.014502975351949977
          powers: {aileron: 1}
        - coefficient: -0.39258198754652257
          powers: {beta: 2, aileron: 1}
        - coefficient: 357.17191683187673
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.4800442814362638
          powers: {beta: 4, aileron: 1}
        - coefficient: 39.92438783776129
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 9.517517934649392
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 48.20269377026091
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.06883496704980076
          powers: {aileron: 1}
        - coefficient: -9.248346077658638
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -47.181082952942766
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 2.315772285010841
          powers: {alpha: 2, aileron: 1}
        - coefficient: -284.1172825497227
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1191.5570096026263
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 38.13042273011894
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.5615193400699443
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.17563919836030426
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3.408150945410931
          powers: {beta: 4, aileron: 1}
        - coefficient: -55.42278484977924
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.882764469772696
          powers: {alpha: 2, aileron: 1}
        - coefficient: -3767.209268137048
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 6246.677016904546
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 256.91402116356124
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -80.14180611034902
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.02224792747545992
          powers: {aileron: 1}
        - coefficient: -207.45078230656668
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 4.694850512014346
          powers: {beta: 2, aileron: 1}
        - coefficient: 59.893423082065524
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.21236943446362597
          powers: {aileron: 1}
        - coefficient: 1.6811534053836514
          powers: {alpha: 1, aileron: 1}
        - coefficient: -301.5601505782585
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -31.503020064417893
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -4.80764263807175
          powers: {beta: 4, aileron: 1}
        - coefficient: 420.1073140541178
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 11.480344734084094
          powers: {alpha: 2, aileron: 1}
        - coefficient: 209.04422069553513
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -33.119457251633854
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1137.5563934029963
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -2.146510154798285
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.6095483560548183
          powers: {aileron: 1}
        - coefficient: 4.541682439618152
          powers: {alpha: 2, aileron: 1}
        - coefficient: -39.498528216890534
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -840.7864408438764
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -31.033389102553045
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 3.248515653340418
          powers: {alpha: 1, aileron: 1}
        - coefficient: 569.827292640511
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -3841.492136252637
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 6.327679531094941
          powers: {beta: 4, aileron: 1}
        - coefficient: 128.69506909374948
          powers: {alpha: 3, aileron: 1}
        - coefficient: 85.29534646752379
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 2624.4218836610967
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
      blend: compact
      hold: rational
    - kind: blended
      name: CX_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -8.321464480554022
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.5082458155457132
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.015172880422833336
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.011453631194990833
          powers: {aileron: 1}
      - - coefficient: -0.0707202625722889
          powers: {aileron: 1}
        - coefficient: -18.5147742278455
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.8936714548718401
          powers: {alpha: 1, aileron: 1}
        - coefficient: 27.950861975366568
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.33461299372032466
          powers: {beta: 6, aileron: 1}
        - coefficient: 5.176759115578076
          powers: {alpha: 2, aileron: 1}
        - coefficient: 19.70307971221195
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: -0.10050550880885394
          powers: {aileron: 1}
        - coefficient: 0.6808419550508239
          powers: {alpha: 1, aileron: 1}
        - coefficient: 48.878348533170765
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.5031069672466281
          powers: {beta: 2, aileron: 1}
        - coefficient: -62.79548009932818
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -297.9572809833209
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.5976211678009066
          powers: {beta: 4, aileron: 1}
        - coefficient: 7.599778382220414
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.04028194057125701
          powers: {aileron: 1}
        - coefficient: 0.562212763271702
          powers: {beta: 2, aileron: 1}
        - coefficient: -107.72830098530127
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.9851180166332361
          powers: {alpha: 3, aileron: 1}
        - coefficient: 4.569777459013144
          powers: {alpha: 2, aileron: 1}
        - coefficient: -4.688303724092513
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 8.893407136758379
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.8531106833424212
          powers: {beta: 4, aileron: 1}
        - coefficient: 174.62452201510968
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.024347246500726404
          powers: {aileron: 1}
        - coefficient: 0.28314668253997777
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.12707511940946295
          powers: {alpha: 1, aileron: 1}
        - coefficient: -4.682422167638295
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 8.78481318948814
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.2117330903894748
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.004789402197858809
          powers: {aileron: 1}
        - coefficient: 0.8035999696987072
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.3577170798345264
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.046908130860044375
          powers: {aileron: 1}
        - coefficient: -0.6171348670079653
          powers: {alpha: 2, aileron: 1}
        - coefficient: -5.144609060738655
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -13.992643547883977
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.08432759322478096
          powers: {alpha: 1, aileron: 1}
        - coefficient: 2.0664290045121088
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.5366083598399823
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.03180293017212968
          powers: {aileron: 1}
        - coefficient: 0.2724679555459273
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.6800331837328897
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.3651299667086848
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.4766548297797196
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.014502975351949977
          powers: {aileron: 1}
        - coefficient: 0.39258198754652257
          powers: {beta: 2, aileron: 1}
        - coefficient: -357.17191683187673
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.4800442814362638
          powers: {beta: 4, aileron: 1}
        - coefficient: -39.92438783776129
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -9.517517934649392
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -48.20269377026091
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.06883496704980076
          powers: {aileron: 1}
        - coefficient: 9.248346077658638
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 47.181082952942766
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -2.315772285010841
          powers: {alpha: 2, aileron: 1}
        - coefficient: 284.1172825497227
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -1191.5570096026263
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -38.13042273011894
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.5615193400699443
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.17563919836030426
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.408150945410931
          powers: {beta: 4, aileron: 1}
        - coefficient: 55.42278484977924
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.882764469772696
          powers: {alpha: 2, aileron: 1}
        - coefficient: 3767.209268137048
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -6246.677016904546
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -256.91402116356124
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 80.14180611034902
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.02224792747545992
          powers: {aileron: 1}
        - coefficient: 207.45078230656668
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -4.694850512014346
          powers: {beta: 2, aileron: 1}
        - coefficient: -59.893423082065524
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.21236943446362597
          powers: {aileron: 1}
        - coefficient: -1.6811534053836514
          powers: {alpha: 1, aileron: 1}
        - coefficient: 301.5601505782585
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 31.503020064417893
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 4.80764263807175
          powers: {beta: 4, aileron: 1}
        - coefficient: -420.1073140541178
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -11.480344734084094
          powers: {alpha: 2, aileron: 1}
        - coefficient: -209.04422069553513
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 33.119457251633854
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1137.5563934029963
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 2.146510154798285
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.6095483560548183
          powers: {aileron: 1}
        - coefficient: -4.541682439618152
          powers: {alpha: 2, aileron: 1}
        - coefficient: 39.498528216890534
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 840.7864408438764
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 31.033389102553045
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -3.248515653340418
          powers: {alpha: 1, aileron: 1}
        - coefficient: -569.827292640511
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 3841.492136252637
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -6.327679531094941
          powers: {beta: 4, aileron: 1}
        - coefficient: -128.69506909374948
          powers: {alpha: 3, aileron: 1}
        - coefficient: -85.29534646752379
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -2624.4218836610967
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
      blend: compact
      hold: rational
    - kind: blended
      name: CX_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -2.011936589128816
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 0.0110073279769453
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.9501773471321501
          powers: {alpha: 1, beta: 3, aileron: 1}
      - []
      - - coefficient: -2.798083173610849
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -0.37719281280120964
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -0.012510682735615158
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.018533647836420038
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.025213251364507073
          powers: {beta: 1, aileron: 1}
      - - coefficient: 0.17783264010094874
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.06555213657094351
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -6.112981270512572
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -7.8640674034212
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.044717603683892854
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.08341254937610575
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.945922541537153
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.010633345207049836
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -15.744210476195393
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.21882672093977296
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.8594525196114358
          powers: {alpha: 1, beta: 1, aileron: 1}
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
      name: CX_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -1.3564437052735745
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.10863738646621356
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.0405990351092662
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.011930733235930153
          powers: {aileron: 1}
      - - coefficient: -0.038538694794356385
          powers: {aileron: 1}
        - coefficient: -0.48990520892157835
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.9176330845149578
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 19.135710279187148
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.09696920892210192
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.09153249419196431
          powers: {beta: 6, aileron: 1}
        - coefficient: -37.45559468811391
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -0.03077487698145407
          powers: {aileron: 1}
        - coefficient: 0.4975485666013262
          powers: {alpha: 1, aileron: 1}
        - coefficient: -62.49046017600038
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1093.1908354155025
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 42.68785189236294
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -73.03407536499225
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.9357803938102506
          powers: {alpha: 2, aileron: 1}
        - coefficient: -545.6230422968333
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -0.017005529157396358
          powers: {aileron: 1}
        - coefficient: 0.21728119412809488
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.0156333709966865
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 3.665002099724078
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.33799348631128945
          powers: {beta: 4, aileron: 1}
        - coefficient: 5.687332082192979
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.29557151978244023
          powers: {alpha: 1, aileron: 1}
        - coefficient: -10.434066463494839
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 4.115106989757424
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.01947819992454137
          powers: {aileron: 1}
        - coefficient: 0.04838730559050289
          powers: {beta: 2, aileron: 1}
        - coefficient: -8.385390942023218
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.4309798506775449
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.02086059977061351
          powers: {aileron: 1}
        - coefficient: -0.09467641475126344
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.11587214569825417
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.222868715623926
          powers: {alpha: 2, aileron: 1}
        - coefficient: -8.180954710523704
          powers: {alpha: 3, aileron: 1}
        - coefficient: -705.980873589853
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 352.1657652629299
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -0.04704064933334932
          powers: {aileron: 1}
        - coefficient: 0.17088181522029738
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.2202838467986799
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.3367600045064894
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.30663914902180883
          powers: {alpha: 3, aileron: 1}
        - coefficient: -7.137547298761829
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 3.282462333266965
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.03125216863984763
          powers: {aileron: 1}
        - coefficient: 0.17140541968645076
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.2971157781639616
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.5624449801134564
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.13149318441643176
          powers: {alpha: 1, aileron: 1}
        - coefficient: -23.778194636348303
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -375.6296337548384
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1.3060042994933463
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 0.3449144371916916
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.5756349811169563
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.016012987601288782
          powers: {aileron: 1}
      - - coefficient: -2.2612189877889306
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 31.103042290337036
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.38280834003052655
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.51936039275163
          powers: {alpha: 2, aileron: 1}
        - coefficient: -42.6952511623424
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.19979031438738293
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.01565340405299796
          powers: {beta: 2, aileron: 1}
        - coefficient: 187.42449242062617
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -280.86409791468947
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.007581648683012908
          powers: {aileron: 1}
      - - coefficient: -1.2226397841676038
          powers: {beta: 2, aileron: 1}
        - coefficient: -22.390196657495988
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.10438210124168532
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.007907620744291997
          powers: {aileron: 1}
        - coefficient: 3392.1541382462283
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1.4438274940165545
          powers: {beta: 4, aileron: 1}
        - coefficient: 75.60620137626573
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 6.20339078867235
          powers: {alpha: 2, aileron: 1}
        - coefficient: 103.99247685696608
          powers: {alpha: 3, aileron: 1}
        - coefficient: 32.829303522095984
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -5012.516912995996
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -105.53888306024044
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -1.0767383183916728
          powers: {beta: 2, aileron: 1}
        - coefficient: 367.9562293518041
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 46.84725947972464
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1683.3024604544682
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 35.762529835061784
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.14697483243992165
          powers: {aileron: 1}
        - coefficient: 0.07888368058818733
          powers: {alpha: 1, aileron: 1}
        - coefficient: -77.31834897410312
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -553.1309331620273
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 3.567706734283192
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.08302695139634345
          powers: {beta: 4, aileron: 1}
        - coefficient: 166.924582508388
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -406.95368694259236
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -55.683953282166236
          powers: {alpha: 2, aileron: 1}
        - coefficient: 9.00803660800777
          powers: {beta: 2, aileron: 1}
        - coefficient: -16.3583994864882
          powers: {beta: 4, aileron: 1}
        - coefficient: -146.93952238080587
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -1.4841411108035865
          powers: {alpha: 1, aileron: 1}
        - coefficient: 374.5922038052836
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -694.5647919749812
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.16785385477333103
          powers: {aileron: 1}
        - coefficient: 63.646254521628194
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -108.76796591518391
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -359.46575858659213
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.4652207579756713
          powers: {beta: 6, aileron: 1}
        - coefficient: 15.096061489215359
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 1.3564437052735745
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.10863738646621356
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.0405990351092662
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.011930733235930153
          powers: {aileron: 1}
      - - coefficient: 0.038538694794356385
          powers: {aileron: 1}
        - coefficient: 0.48990520892157835
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.9176330845149578
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -19.135710279187148
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.09696920892210192
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.09153249419196431
          powers: {beta: 6, aileron: 1}
        - coefficient: 37.45559468811391
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 0.03077487698145407
          powers: {aileron: 1}
        - coefficient: -0.4975485666013262
          powers: {alpha: 1, aileron: 1}
        - coefficient: 62.49046017600038
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1093.1908354155025
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -42.68785189236294
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 73.03407536499225
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.9357803938102506
          powers: {alpha: 2, aileron: 1}
        - coefficient: 545.6230422968333
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 0.017005529157396358
          powers: {aileron: 1}
        - coefficient: -0.21728119412809488
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.0156333709966865
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.665002099724078
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.33799348631128945
          powers: {beta: 4, aileron: 1}
        - coefficient: -5.687332082192979
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.29557151978244023
          powers: {alpha: 1, aileron: 1}
        - coefficient: 10.434066463494839
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -4.115106989757424
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.01947819992454137
          powers: {aileron: 1}
        - coefficient: -0.04838730559050289
          powers: {beta: 2, aileron: 1}
        - coefficient: 8.385390942023218
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.4309798506775449
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.02086059977061351
          powers: {aileron: 1}
        - coefficient: 0.09467641475126344
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.11587214569825417
          powers: {beta: 4, aileron: 1}
        - coefficient: -1.222868715623926
          powers: {alpha: 2, aileron: 1}
        - coefficient: 8.180954710523704
          powers: {alpha: 3, aileron: 1}
        - coefficient: 705.980873589853
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -352.1657652629299
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 0.04704064933334932
          powers: {aileron: 1}
        - coefficient: -0.17088181522029738
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.2202838467986799
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.3367600045064894
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.30663914902180883
          powers: {alpha: 3, aileron: 1}
        - coefficient: 7.137547298761829
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -3.282462333266965
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.03125216863984763
          powers: {aileron: 1}
        - coefficient: -0.17140541968645076
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.2971157781639616
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.5624449801134564
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.13149318441643176
          powers: {alpha: 1, aileron: 1}
        - coefficient: 23.778194636348303
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 375.6296337548384
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -1.3060042994933463
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.3449144371916916
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.5756349811169563
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.016012987601288782
          powers: {aileron: 1}
      - - coefficient: 2.2612189877889306
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -31.103042290337036
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.38280834003052655
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 0.51936039275163
          powers: {alpha: 2, aileron: 1}
        - coefficient: 42.6952511623424
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.19979031438738293
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.01565340405299796
          powers: {beta: 2, aileron: 1}
        - coefficient: -187.42449242062617
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 280.86409791468947
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.007581648683012908
          powers: {aileron: 1}
      - - coefficient: 1.2226397841676038
          powers: {beta: 2, aileron: 1}
        - coefficient: 22.390196657495988
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.10438210124168532
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.007907620744291997
          powers: {aileron: 1}
        - coefficient: -3392.1541382462283
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -1.4438274940165545
          powers: {beta: 4, aileron: 1}
        - coefficient: -75.60620137626573
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -6.20339078867235
          powers: {alpha: 2, aileron: 1}
        - coefficient: -103.99247685696608
          powers: {alpha: 3, aileron: 1}
        - coefficient: -32.829303522095984
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 5012.516912995996
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 105.53888306024044
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 1.0767383183916728
          powers: {beta: 2, aileron: 1}
        - coefficient: -367.9562293518041
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -46.84725947972464
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1683.3024604544682
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -35.762529835061784
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.14697483243992165
          powers: {aileron: 1}
        - coefficient: -0.07888368058818733
          powers: {alpha: 1, aileron: 1}
        - coefficient: 77.31834897410312
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 553.1309331620273
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -3.567706734283192
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.08302695139634345
          powers: {beta: 4, aileron: 1}
        - coefficient: -166.924582508388
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 406.95368694259236
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 55.683953282166236
          powers: {alpha: 2, aileron: 1}
        - coefficient: -9.00803660800777
          powers: {beta: 2, aileron: 1}
        - coefficient: 16.3583994864882
          powers: {beta: 4, aileron: 1}
        - coefficient: 146.93952238080587
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 1.4841411108035865
          powers: {alpha: 1, aileron: 1}
        - coefficient: -374.5922038052836
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 694.5647919749812
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.16785385477333103
          powers: {aileron: 1}
        - coefficient: -63.646254521628194
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 108.76796591518391
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 359.46575858659213
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.4652207579756713
          powers: {beta: 6, aileron: 1}
        - coefficient: -15.096061489215359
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.034143897635085144
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.029208639933352005
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.016551808970931562
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.025919638650635585
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.035639091006048576
          powers: {beta: 1, rudder: 1}
      - []
      - []
      - - coefficient: 0.04067087416778234
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.045656106847030406
          powers: {beta: 1, rudder: 1}
      - - coefficient: -1.4609322705197012
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.11795886706265594
          powers: {beta: 5, rudder: 1}
      - - coefficient: -797.3337775209568
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 9.542731827341916
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.07557663811932702
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.08158944401188983
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.2680353922232678
          powers: {beta: 5, rudder: 1}
        - coefficient: -1.5832997126388175
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 1196.170746106072
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: 6.344930697667235
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 60.578130245173305
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.10896040370366163
          powers: {beta: 1, rudder: 1}
        - coefficient: -4.823983739078018
          powers: {beta: 5, rudder: 1}
        - coefficient: 3.1553453895081227
          powers: {beta: 3, rudder: 1}
        - coefficient: -19.374784408776744
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 14.627504606158883
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.9771749715325624
          powers: {beta: 1, rudder: 1}
        - coefficient: 6.399464709406064
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 60.09247452218199
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -13.853485502745635
          powers: {beta: 5, rudder: 1}
        - coefficient: 9.162126387751243
          powers: {beta: 3, rudder: 1}
        - coefficient: 456.7604532622936
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -88.68979383209789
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
      blend: compact
      hold: rational
    - kind: blended
      name: CX_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.03921953482629015
          powers: {rudder: 1}
      - - coefficient: 0.04399391603662147
          powers: {rudder: 1}
      - - coefficient: 0.05473757188290844
          powers: {rudder: 1}
      - - coefficient: 0.04090018314394084
          powers: {rudder: 1}
        - coefficient: -0.025848881737830173
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.7676217681834844
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.02544015074478559
          powers: {rudder: 1}
        - coefficient: 0.08885702184539991
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.10297479588204259
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.01646936288365252
          powers: {rudder: 1}
        - coefficient: 0.09217750010746997
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.016147097555185706
          powers: {rudder: 1}
        - coefficient: 0.045206546514627244
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.009606160718174134
          powers: {rudder: 1}
      - - coefficient: 1.5232180820392374
          powers: {alpha: 3, rudder: 1}
        - coefficient: 0.07654203435853048
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.926594926264561
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: -0.9151613896002099
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.05321998616397428
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.0211813848596265
          powers: {rudder: 1}
        - coefficient: -0.156411859626577
          powers: {alpha: 1, rudder: 1}
        - coefficient: -10.714924514909466
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 3882.4645895081662
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 10.948334415060582
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.4985601949854881
          powers: {beta: 4, rudder: 1}
        - coefficient: 197.06949974301605
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.01905729685789767
          powers: {rudder: 1}
        - coefficient: -4696.662565952761
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -9.184410697390913
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.6309250527345259
          powers: {beta: 2, rudder: 1}
        - coefficient: -254.82312918069496
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: 69.45489781707951
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 268.4597768883511
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -95.2633454996704
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -410.3166909333568
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 2.283975186415124
          powers: {beta: 2, rudder: 1}
        - coefficient: -3.624115474078623
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.9020432813673633
          powers: {alpha: 1, rudder: 1}
        - coefficient: 15.266944373174894
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.042896155869531986
          powers: {rudder: 1}
      - - coefficient: 16.472572755010635
          powers: {beta: 2, rudder: 1}
        - coefficient: -152.980762840646
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -2759.17857734284
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 104.65605823309654
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -23.96599133667401
          powers: {beta: 4, rudder: 1}
        - coefficient: 1716.8053914573638
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 109.09954923047032
          powers: {alpha: 3, rudder: 1}
        - coefficient: 0.1817899493761717
          powers: {rudder: 1}
        - coefficient: 1.9117773098356146
          powers: {alpha: 1, rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.03921953482629015
          powers: {rudder: 1}
      - - coefficient: -0.04399391603662147
          powers: {rudder: 1}
      - - coefficient: -0.05473757188290844
          powers: {rudder: 1}
      - - coefficient: -0.04090018314394084
          powers: {rudder: 1}
        - coefficient: 0.025848881737830173
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.7676217681834844
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.02544015074478559
          powers: {rudder: 1}
        - coefficient: -0.08885702184539991
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.10297479588204259
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.01646936288365252
          powers: {rudder: 1}
        - coefficient: -0.09217750010746997
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.016147097555185706
          powers: {rudder: 1}
        - coefficient: -0.045206546514627244
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.009606160718174134
          powers: {rudder: 1}
      - - coefficient: -1.5232180820392374
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.07654203435853048
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.926594926264561
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: 0.9151613896002099
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.05321998616397428
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.0211813848596265
          powers: {rudder: 1}
        - coefficient: 0.156411859626577
          powers: {alpha: 1, rudder: 1}
        - coefficient: 10.714924514909466
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: -3882.4645895081662
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -10.948334415060582
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.4985601949854881
          powers: {beta: 4, rudder: 1}
        - coefficient: -197.06949974301605
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.01905729685789767
          powers: {rudder: 1}
        - coefficient: 4696.662565952761
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 9.184410697390913
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.6309250527345259
          powers: {beta: 2, rudder: 1}
        - coefficient: 254.82312918069496
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: -69.45489781707951
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -268.4597768883511
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 95.2633454996704
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 410.3166909333568
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -2.283975186415124
          powers: {beta: 2, rudder: 1}
        - coefficient: 3.624115474078623
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.9020432813673633
          powers: {alpha: 1, rudder: 1}
        - coefficient: -15.266944373174894
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.042896155869531986
          powers: {rudder: 1}
      - - coefficient: -16.472572755010635
          powers: {beta: 2, rudder: 1}
        - coefficient: 152.980762840646
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 2759.17857734284
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -104.65605823309654
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 23.96599133667401
          powers: {beta: 4, rudder: 1}
        - coefficient: -1716.8053914573638
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -109.09954923047032
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.1817899493761717
          powers: {rudder: 1}
        - coefficient: -1.9117773098356146
          powers: {alpha: 1, rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.025968209009754065
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.028883591871438956
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.02898215591534259
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.07407437027306335
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 0.04387835957478458
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.32128807103215623
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.508865003569889
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.04643736081506021
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.1274913844574247
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.08139182157643708
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.022562980126527844
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.07097818737224898
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.054273002802190176
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.008048212969509187
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.06508042466072964
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.04006802426494763
          powers: {beta: 5, rudder: 1}
      - []
      - - coefficient: 176.41553898469778
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -4.071043372009474
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.7979088954231156
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 4.517424899893073
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 21.21260884069097
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -134.6775132410293
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -387.9616497440724
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -53.516933357849375
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.11012144842323597
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.18199558703664992
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 315.7454041878558
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.32979751074548586
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 0.13073202634383838
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 1.6611667967027082
          powers: {beta: 3, rudder: 1}
        - coefficient: -4.086392756687396
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -28.547023169406867
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1.736123311806354
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.2627547383045238
          powers: {beta: 1, rudder: 1}
        - coefficient: 24.40886040337103
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -9.207289112009404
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.047397006539477496
          powers: {rudder: 1}
      - - coefficient: -0.04722006135891717
          powers: {rudder: 1}
      - - coefficient: -0.05429350320717727
          powers: {rudder: 1}
        - coefficient: 0.011445253999888006
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.6142647397343667
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.07956332293812704
          powers: {beta: 6, rudder: 1}
      - - coefficient: -0.04101176918432724
          powers: {rudder: 1}
        - coefficient: 0.08587301369238584
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.1664670505043038
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.02626623890904284
          powers: {rudder: 1}
        - coefficient: 0.09247670460417336
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.03911183896887249
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.4101338988990664
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.022826858620695938
          powers: {rudder: 1}
        - coefficient: -0.029364053226724664
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.2696821633913889
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.025671875287307005
          powers: {rudder: 1}
        - coefficient: -2.9719984072700885
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.08097192445249371
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.49731173220477415
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.015632400614311003
          powers: {rudder: 1}
        - coefficient: 0.10572228379014009
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.008295216389304267
          powers: {rudder: 1}
        - coefficient: 0.05525575159054887
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.11301002312891088
          powers: {beta: 6, rudder: 1}
      - - coefficient: -0.25291900097022746
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.08624235930055059
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.09164321317866884
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.8479567956466134
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.7751487224199949
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.28210888489944846
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.2766154723104967
          powers: {beta: 2, rudder: 1}
        - coefficient: -69.85347258907487
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.5987631738131711
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.0349458851731586
          powers: {alpha: 1, rudder: 1}
        - coefficient: -24.56781679362649
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 8.06375162154707
          powers: {alpha: 3, rudder: 1}
        - coefficient: 43.28730456196548
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: -4.28200099999486
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -4.668715550758699
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 0.0024926896814622085
          powers: {rudder: 1}
        - coefficient: 306.1291392357252
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 14.826598437052503
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 7.94691405074054
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.31776020845401715
          powers: {alpha: 1, rudder: 1}
        - coefficient: -49.75737065670224
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.017951640255655193
          powers: {beta: 6, rudder: 1}
      - - coefficient: 18.93362519886933
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -3.4256829922923284
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -0.8708368929316291
          powers: {beta: 2, rudder: 1}
        - coefficient: -5.988475716814378
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -92.97871254030476
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 20.642621337712704
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.15462289431397822
          powers: {alpha: 1, rudder: 1}
        - coefficient: 6.855723522353156
          powers: {alpha: 2, rudder: 1}
        - coefficient: 2.226885946460253
          powers: {beta: 4, rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.047397006539477496
          powers: {rudder: 1}
      - - coefficient: 0.04722006135891717
          powers: {rudder: 1}
      - - coefficient: 0.05429350320717727
          powers: {rudder: 1}
        - coefficient: -0.011445253999888006
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.6142647397343667
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.07956332293812704
          powers: {beta: 6, rudder: 1}
      - - coefficient: 0.04101176918432724
          powers: {rudder: 1}
        - coefficient: -0.08587301369238584
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.1664670505043038
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.02626623890904284
          powers: {rudder: 1}
        - coefficient: -0.09247670460417336
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.03911183896887249
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.4101338988990664
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.022826858620695938
          powers: {rudder: 1}
        - coefficient: 0.029364053226724664
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.2696821633913889
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.025671875287307005
          powers: {rudder: 1}
        - coefficient: 2.9719984072700885
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.08097192445249371
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.49731173220477415
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.015632400614311003
          powers: {rudder: 1}
        - coefficient: -0.10572228379014009
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.008295216389304267
          powers: {rudder: 1}
        - coefficient: -0.05525575159054887
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.11301002312891088
          powers: {beta: 6, rudder: 1}
      - - coefficient: 0.25291900097022746
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.08624235930055059
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.09164321317866884
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.8479567956466134
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.7751487224199949
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.28210888489944846
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.2766154723104967
          powers: {beta: 2, rudder: 1}
        - coefficient: 69.85347258907487
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 0.5987631738131711
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.0349458851731586
          powers: {alpha: 1, rudder: 1}
        - coefficient: 24.56781679362649
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -8.06375162154707
          powers: {alpha: 3, rudder: 1}
        - coefficient: -43.28730456196548
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: 4.28200099999486
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 4.668715550758699
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.0024926896814622085
          powers: {rudder: 1}
        - coefficient: -306.1291392357252
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -14.826598437052503
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -7.94691405074054
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.31776020845401715
          powers: {alpha: 1, rudder: 1}
        - coefficient: 49.75737065670224
          powers: {alpha: 3, rudder: 1}
        - coefficient: 0.017951640255655193
          powers: {beta: 6, rudder: 1}
      - - coefficient: -18.93362519886933
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 3.4256829922923284
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 0.8708368929316291
          powers: {beta: 2, rudder: 1}
        - coefficient: 5.988475716814378
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 92.97871254030476
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -20.642621337712704
          powers: {alpha: 3, rudder: 1}
        - coefficient: 0.15462289431397822
          powers: {alpha: 1, rudder: 1}
        - coefficient: -6.855723522353156
          powers: {alpha: 2, rudder: 1}
        - coefficient: -2.226885946460253
          powers: {beta: 4, rudder: 1}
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
      - - coefficient: -0.9866979463408047
          powers: {beta: 1}
        - coefficient: -0.4665236598601663
          powers: {alpha: 2, beta: 1}
      - - coefficient: -1.008761975605551
          powers: {beta: 1}
        - coefficient: -0.17461824448710153
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.009972224931341
          powers: {beta: 1}
        - coefficient: 0.26177314590586825
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.0028664500826192
          powers: {beta: 1}
        - coefficient: -0.2761934200355538
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.5816213112879923
          powers: {alpha: 2, beta: 1}
      - - coefficient: -1.0406253556863962
          powers: {beta: 1}
        - coefficient: -0.3127034190815173
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.1175170058535002
          powers: {beta: 1}
        - coefficient: -0.3495406743236354
          powers: {alpha: 1, beta: 1}
        - coefficient: 1.2485432021410947
          powers: {alpha: 2, beta: 1}
      - - coefficient: -1.1406456923020951
          powers: {beta: 1}
        - coefficient: 1.7277152819107056
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.1820260746205281
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.0159188432298432
          powers: {beta: 1}
        - coefficient: -0.09088441087564388
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.039530410476119444
          powers: {beta: 3}
        - coefficient: -71.91969672981969
          powers: {alpha: 3, beta: 1}
        - coefficient: 0.21962165691093796
          powers: {alpha: 1, beta: 5}
        - coefficient: 328.02031432275663
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.774665729695705
          powers: {alpha: 1, beta: 1}
        - coefficient: -386.4153705421441
          powers: {alpha: 3, beta: 5}
        - coefficient: -43.25382986212894
          powers: {alpha: 2, beta: 5}
        - coefficient: -7.3912290348985525
          powers: {alpha: 2, beta: 1}
        - coefficient: 37.48837308804701
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.04870611927049715
          powers: {beta: 5}
        - coefficient: 6.97115903143378e-16
          powers: {beta: 4}
        - coefficient: -1.4614191068669476e-15
          powers: {beta: 6}
      - - coefficient: -1.2776094934021756
          powers: {beta: 1}
        - coefficient: 1.5562443109742148
          powers: {beta: 3}
        - coefficient: -27.07595847812262
          powers: {alpha: 1, beta: 5}
        - coefficient: -1.327861159534603
          powers: {beta: 5}
        - coefficient: -4.327215833925374
          powers: {alpha: 1, beta: 1}
        - coefficient: 24.281918806628497
          powers: {alpha: 1, beta: 3}
        - coefficient: 23.951159968040958
          powers: {alpha: 2, beta: 3}
        - coefficient: -1.8732451071383218
          powers: {alpha: 2, beta: 1}
        - coefficient: -29.90344873861727
          powers: {alpha: 2, beta: 5}
        - coefficient: -1.5691149674226903
          powers: {alpha: 3, beta: 1}
        - coefficient: -27.227581694608283
          powers: {alpha: 3, beta: 3}
        - coefficient: 114.74231500087402
          powers: {alpha: 3, beta: 5}
        - coefficient: 8.335236461630927e-17
          powers: {beta: 2}
        - coefficient: -2.927721582693735e-16
          powers: {beta: 6}
      - - coefficient: -2.596317363409707
          powers: {beta: 1}
        - coefficient: 9.82472326927196
          powers: {beta: 3}
        - coefficient: -31.79375978225482
          powers: {alpha: 1, beta: 5}
        - coefficient: -10.464364736628387
          powers: {beta: 5}
        - coefficient: 11.333173652229839
          powers: {alpha: 2, beta: 1}
        - coefficient: 26.833692636387514
          powers: {alpha: 1, beta: 3}
        - coefficient: -3.583498174195693
          powers: {alpha: 1, beta: 1}
        - coefficient: -169.66435087468562
          powers: {alpha: 3, beta: 3}
        - coefficient: -31.601102850660126
          powers: {alpha: 3, beta: 5}
        - coefficient: 63.047685567709145
          powers: {alpha: 3, beta: 1}
        - coefficient: -29.13035528975209
          powers: {alpha: 2, beta: 3}
        - coefficient: -16.347987218010363
          powers: {alpha: 2, beta: 5}
        - coefficient: 2.28524536494434e-15
          powers: {beta: 6}
        - coefficient: -6.102088645021186e-16
          powers: {beta: 2}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.019525925998976627
          powers: {aileron: 1}
        - coefficient: 1.5880904602276864
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.025262457665076482
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.33785530043092826
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.7566078773189744
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.33450138753111075
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.004904740167063398
          powers: {aileron: 1}
      - - coefficient: 0.0062230659106797745
          powers: {aileron: 1}
        - coefficient: 0.04132193728404216
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.47025103251336564
          powers: {alpha: 1, aileron: 1}
        - coefficient: 97.9914002944253
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.012071322888656361
          powers: {aileron: 1}
        - coefficient: 0.033631278972988086
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.010057526641071722
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.02653743102930041
          powers: {aileron: 1}
        - coefficient: 0.10356437389900854
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.02739354481747239
          powers: {aileron: 1}
        - coefficient: -2.001754379013921
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 185.0100029161749
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 0.11838946049167773
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.04005096135016248
          powers: {aileron: 1}
      - - coefficient: 0.048643309768155174
          powers: {aileron: 1}
      - - coefficient: 0.02239677305110231
          powers: {aileron: 1}
        - coefficient: -0.3820361194229108
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 4.654212427681952
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.1282290453122812
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.07214074779166414
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.7697974063276815
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.24322355894834813
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.1877236740419737
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.50350565791231
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.1280358841547447
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 1.959672204519896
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
      blend: compact
      hold: rational
    - kind: blended
      name: CY_aileron+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 2.065940127202199
          powers: {beta: 5, aileron: 1}
        - coefficient: -21.625045288608113
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.6869954989187324
          powers: {beta: 3, aileron: 1}
        - coefficient: 97.68049280750235
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 81.31532866960346
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.33011301683658834
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.31484615268638527
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.028808840096816498
          powers: {beta: 1, aileron: 1}
        - coefficient: 109.77899866818862
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -15.562482046538758
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -116.21097675960233
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -0.1742315041644554
          powers: {beta: 5, aileron: 1}
        - coefficient: 28.18266171427071
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 8665.863453745511
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.20944306689744827
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.8921259820183968
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.8011179274963593
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 94.70082019272445
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -77.81344857166377
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -7291.890256715632
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 1.028067132710143
          powers: {beta: 3, aileron: 1}
        - coefficient: 343.54129323237294
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -19.55097763511054
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -437.0715834876069
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.22249989660014022
          powers: {beta: 1, aileron: 1}
        - coefficient: 93.08871935787099
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -5689.427125209578
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.8240784477985357
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 130.625442565287
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 10460.05741914327
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 0.15526171048848952
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.4308047688935943
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -14.648543091752273
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 8.145616449094561
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 89.9486758058852
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 370.9047840258732
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -3.127952194578296
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.708629553797292
          powers: {beta: 3, aileron: 1}
        - coefficient: -76.32678665390083
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -953.8719288281255
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.3629035667817824
          powers: {beta: 1, aileron: 1}
        - coefficient: -91.21810861478858
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 670.2029052322574
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -5.714168465964274
          powers: {beta: 5, aileron: 1}
        - coefficient: 3.3413940300128853
          powers: {beta: 3, aileron: 1}
        - coefficient: -244.92410802096632
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 262.36478281871547
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 6.149812593297814
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.1694960896773494
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -24.298457820480433
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1.3283677096859978
          powers: {beta: 1, aileron: 1}
        - coefficient: 44.13505263831526
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1.7572182070464104
          powers: {beta: 3, aileron: 1}
        - coefficient: 30.497960925722005
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 8.266992855498993
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -2.384934159747486
          powers: {beta: 1, aileron: 1}
        - coefficient: -76.77631003604944
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 624.9256283172073
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 74.41901781507164
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2.9939426548115904
          powers: {beta: 5, aileron: 1}
        - coefficient: 149.8031484784976
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -590.2010694774583
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 9.335290671926112
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 8754.273927200595
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -12.955380447812232
          powers: {beta: 3, aileron: 1}
        - coefficient: 19.127111401957993
          powers: {beta: 5, aileron: 1}
        - coefficient: 561.5551261967641
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -9226.718784254836
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1479.5042651965464
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 25.924857019831276
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -142.01406544657087
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 179.65258812400063
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1385.418392322265
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.37104831512786435
          powers: {beta: 1, aileron: 1}
      - - coefficient: 125.63070624934784
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 7.942440794987233
          powers: {beta: 1, aileron: 1}
        - coefficient: -33.270194131764484
          powers: {beta: 3, aileron: 1}
        - coefficient: -260.93396152174114
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -348.7264994881032
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 40.06863890947797
          powers: {beta: 5, aileron: 1}
        - coefficient: 276.25182450456737
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1472.9465492060474
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -848.6406568371964
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1793.4617594677472
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -6459.46312831266
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 9718.144788191048
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 31.350139701353026
          powers: {beta: 1, aileron: 1}
        - coefficient: 262.7905524764645
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -88.87778420996779
          powers: {beta: 3, aileron: 1}
        - coefficient: -664.42105642527
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 90.88046690176672
          powers: {beta: 5, aileron: 1}
        - coefficient: -245.5004806470295
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 555.5008825807387
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -22178.92736963978
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 76689.8097443438
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -632.2677204578989
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -63108.28907219275
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 702.7602066717874
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 70.95081934911173
          powers: {beta: 1, aileron: 1}
        - coefficient: 66.48544583446294
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -157.44751381405143
          powers: {beta: 3, aileron: 1}
        - coefficient: 124.75090035420169
          powers: {beta: 5, aileron: 1}
        - coefficient: 207.0179114635063
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1231.918829613331
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3426.9179392549913
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1400.0289569661556
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -8726.402773492548
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 758.9450842416031
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -278.2279447069706
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 27265.56733156478
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 67.00477553105661
          powers: {beta: 1, aileron: 1}
        - coefficient: -79.3925750972006
          powers: {beta: 3, aileron: 1}
        - coefficient: 695.4462255974448
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 57.92551339759028
          powers: {beta: 5, aileron: 1}
        - coefficient: -747.3176079918373
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -9985.860571964877
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 11320.812245650164
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -20.022862497371918
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 24621.107974461673
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -73800.22256503727
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 3017.8584872306014
          powers: {alpha: 2, beta: 1, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -2.065940127202199
          powers: {beta: 5, aileron: 1}
        - coefficient: 21.625045288608113
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.6869954989187324
          powers: {beta: 3, aileron: 1}
        - coefficient: -97.68049280750235
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -81.31532866960346
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.33011301683658834
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.31484615268638527
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.028808840096816498
          powers: {beta: 1, aileron: 1}
        - coefficient: -109.77899866818862
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 15.562482046538758
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 116.21097675960233
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 0.1742315041644554
          powers: {beta: 5, aileron: 1}
        - coefficient: -28.18266171427071
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -8665.863453745511
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.20944306689744827
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.8921259820183968
          powers: {beta: 3, aileron: 1}
        - coefficient: 1.8011179274963593
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -94.70082019272445
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 77.81344857166377
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 7291.890256715632
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -1.028067132710143
          powers: {beta: 3, aileron: 1}
        - coefficient: -343.54129323237294
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 19.55097763511054
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 437.0715834876069
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.22249989660014022
          powers: {beta: 1, aileron: 1}
        - coefficient: -93.08871935787099
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 5689.427125209578
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.8240784477985357
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -130.625442565287
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -10460.05741914327
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -0.15526171048848952
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.4308047688935943
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 14.648543091752273
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -8.145616449094561
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -89.9486758058852
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -370.9047840258732
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 3.127952194578296
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.708629553797292
          powers: {beta: 3, aileron: 1}
        - coefficient: 76.32678665390083
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 953.8719288281255
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.3629035667817824
          powers: {beta: 1, aileron: 1}
        - coefficient: 91.21810861478858
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -670.2029052322574
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 5.714168465964274
          powers: {beta: 5, aileron: 1}
        - coefficient: -3.3413940300128853
          powers: {beta: 3, aileron: 1}
        - coefficient: 244.92410802096632
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -262.36478281871547
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -6.149812593297814
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1.1694960896773494
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 24.298457820480433
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.3283677096859978
          powers: {beta: 1, aileron: 1}
        - coefficient: -44.13505263831526
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.7572182070464104
          powers: {beta: 3, aileron: 1}
        - coefficient: -30.497960925722005
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -8.266992855498993
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 2.384934159747486
          powers: {beta: 1, aileron: 1}
        - coefficient: 76.77631003604944
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -624.9256283172073
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -74.41901781507164
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2.9939426548115904
          powers: {beta: 5, aileron: 1}
        - coefficient: -149.8031484784976
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 590.2010694774583
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -9.335290671926112
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -8754.273927200595
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 12.955380447812232
          powers: {beta: 3, aileron: 1}
        - coefficient: -19.127111401957993
          powers: {beta: 5, aileron: 1}
        - coefficient: -561.5551261967641
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 9226.718784254836
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -1479.5042651965464
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -25.924857019831276
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 142.01406544657087
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -179.65258812400063
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1385.418392322265
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.37104831512786435
          powers: {beta: 1, aileron: 1}
      - - coefficient: -125.63070624934784
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -7.942440794987233
          powers: {beta: 1, aileron: 1}
        - coefficient: 33.270194131764484
          powers: {beta: 3, aileron: 1}
        - coefficient: 260.93396152174114
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 348.7264994881032
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -40.06863890947797
          powers: {beta: 5, aileron: 1}
        - coefficient: -276.25182450456737
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1472.9465492060474
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 848.6406568371964
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1793.4617594677472
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 6459.46312831266
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -9718.144788191048
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -31.350139701353026
          powers: {beta: 1, aileron: 1}
        - coefficient: -262.7905524764645
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 88.87778420996779
          powers: {beta: 3, aileron: 1}
        - coefficient: 664.42105642527
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -90.88046690176672
          powers: {beta: 5, aileron: 1}
        - coefficient: 245.5004806470295
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -555.5008825807387
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 22178.92736963978
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -76689.8097443438
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 632.2677204578989
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 63108.28907219275
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -702.7602066717874
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -70.95081934911173
          powers: {beta: 1, aileron: 1}
        - coefficient: -66.48544583446294
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 157.44751381405143
          powers: {beta: 3, aileron: 1}
        - coefficient: -124.75090035420169
          powers: {beta: 5, aileron: 1}
        - coefficient: -207.0179114635063
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1231.918829613331
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3426.9179392549913
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1400.0289569661556
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 8726.402773492548
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -758.9450842416031
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 278.2279447069706
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -27265.56733156478
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -67.00477553105661
          powers: {beta: 1, aileron: 1}
        - coefficient: 79.3925750972006
          powers: {beta: 3, aileron: 1}
        - coefficient: -695.4462255974448
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -57.92551339759028
          powers: {beta: 5, aileron: 1}
        - coefficient: 747.3176079918373
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 9985.860571964877
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -11320.812245650164
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 20.022862497371918
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -24621.107974461673
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 73800.22256503727
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -3017.8584872306014
          powers: {alpha: 2, beta: 1, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.008932901967700113
          powers: {aileron: 1}
        - coefficient: -0.6197058883655704
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.025556980550482923
          powers: {aileron: 1}
        - coefficient: -0.2091403407751047
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.5974402017439262
          powers: {alpha: 2, aileron: 1}
        - coefficient: 2.0495074358780596
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.023904129561990867
          powers: {aileron: 1}
        - coefficient: 0.33006471857387315
          powers: {alpha: 1, aileron: 1}
        - coefficient: -78.7769045689543
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.8707358257745361
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.02626878905711375
          powers: {aileron: 1}
        - coefficient: -0.07080134346217731
          powers: {alpha: 1, aileron: 1}
        - coefficient: -7.873078917250346
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.03810924667448147
          powers: {aileron: 1}
        - coefficient: -0.03347394281606804
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.2246651980329064
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.05652638052628738
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.78972645811427
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.03058750961072158
          powers: {aileron: 1}
        - coefficient: 1.4899005351915047
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -106.98204186991819
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -1.2579899690604441
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.020742367707210642
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.03363716887923104
          powers: {aileron: 1}
        - coefficient: -0.42848259963178276
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.042673354089263545
          powers: {aileron: 1}
      - - coefficient: -0.024139269108119116
          powers: {aileron: 1}
        - coefficient: 0.3047167113717308
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 2.7593246499815227
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.009752454961279057
          powers: {aileron: 1}
        - coefficient: 0.1462372960901933
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.3836987794367089
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.5677054527237679
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.03773271058760656
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.12200809514859436
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.591868728084918
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.251028718336783
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.9026715939670171
          powers: {alpha: 1, beta: 2, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.5769847542908588
          powers: {beta: 3, aileron: 1}
        - coefficient: -123.20489707101996
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 8.319028533459983
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 404.4124902907614
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 9.251269870105514
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1.3491027955818813
          powers: {beta: 5, aileron: 1}
        - coefficient: -40.580932550619856
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -819.66226861128
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.24573362944312194
          powers: {beta: 3, aileron: 1}
        - coefficient: 79.39804735899321
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 0.6033596821143449
          powers: {beta: 5, aileron: 1}
        - coefficient: -9.429955217932623
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.052456800033105176
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.039686533897304775
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.743956107169325
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2862.954181535353
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.72045437546058
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 647.7977773255992
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 30.913584621834865
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -344.6294207139182
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -0.8802593964722987
          powers: {beta: 5, aileron: 1}
        - coefficient: -162.1096768707741
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -3679.020272204225
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.8567666495892726
          powers: {beta: 3, aileron: 1}
        - coefficient: 686.6843476189873
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 6.71215014610448
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.09661426137762252
          powers: {beta: 1, aileron: 1}
        - coefficient: 3920.0718143406602
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1.0120890366439597
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 5.272321281560997
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.48327115356931183
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.21863475483056358
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.2522436592968008
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.2048949941399334
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 81.45508759582195
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 654.2297733475016
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1768.5823259901554
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.7210424227327651
          powers: {beta: 3, aileron: 1}
        - coefficient: 38.79627949707377
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -27.32812284700893
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 57.91541278488563
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4.695651338192363
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -79.80194964324419
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.14934740128747503
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.584912627040682
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.9411096660672894
          powers: {beta: 3, aileron: 1}
        - coefficient: 24.12462236430357
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -22.611550391987386
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 566.780610205507
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 3.910459794124061
          powers: {beta: 3, aileron: 1}
        - coefficient: -2160.987329629615
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -4.825506033628988
          powers: {beta: 5, aileron: 1}
        - coefficient: 515.9348043559182
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -303.15885890842475
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1906.6450218185307
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 142.52482012805368
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 45.707320589059506
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -65.9343859371703
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.012472094588331322
          powers: {beta: 1, aileron: 1}
        - coefficient: 6.278906366338238
          powers: {beta: 3, aileron: 1}
        - coefficient: -7.579020918192403
          powers: {beta: 5, aileron: 1}
        - coefficient: 6.185880634638028
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -4.359461421855904
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 6.112157007444479
          powers: {beta: 3, aileron: 1}
        - coefficient: -2600.155324226463
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 129.50436651075748
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -7.159273658520832
          powers: {beta: 5, aileron: 1}
        - coefficient: -189.21223268824792
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1.146739316162253
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.4623257226335231
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -28.17511646866595
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 148.40876970924802
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1.1967442259035914
          powers: {beta: 1, aileron: 1}
        - coefficient: 282.70562340667715
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1197.7291088155873
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -6.753979278651983
          powers: {beta: 5, aileron: 1}
        - coefficient: 4.5932023142157945
          powers: {beta: 3, aileron: 1}
        - coefficient: 1712.7786273876243
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -71.0758971860913
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -3200.4594932618816
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 25.002063797024576
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -8.082283451811746
          powers: {beta: 1, aileron: 1}
        - coefficient: -85.16288209175478
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 85.42132434105397
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 11.86836666593816
          powers: {beta: 3, aileron: 1}
        - coefficient: 282.03493083261645
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 11431.774676581903
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -21863.6070173429
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -1053.304429323694
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -12.429076291538571
          powers: {beta: 5, aileron: 1}
        - coefficient: 1090.8115057995308
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 3218.83468860115
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -21.47693903658777
          powers: {beta: 1, aileron: 1}
        - coefficient: 38.450946458661925
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -322.6212179132966
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1039.3700387920621
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 294.3598540070617
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.8934203157014874
          powers: {beta: 5, aileron: 1}
        - coefficient: -3904.5007892765984
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 3265.783852396564
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 16.776604492612993
          powers: {beta: 3, aileron: 1}
        - coefficient: 18933.420148220204
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 8549.15940536374
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -25825.108798353172
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -3.340382224346124
          powers: {beta: 1, aileron: 1}
        - coefficient: -5715.5030144725115
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -88.96290081121337
          powers: {beta: 3, aileron: 1}
        - coefficient: 730.6852529026477
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 100.38139620655778
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 8502.78565188851
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 96.53283346197406
          powers: {beta: 5, aileron: 1}
        - coefficient: -734.8589456765741
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -3058.1267926059486
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -12094.640676357905
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 20275.347521854073
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -4913.310994042859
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
      name: CY_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.5769847542908588
          powers: {beta: 3, aileron: 1}
        - coefficient: 123.20489707101996
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -8.319028533459983
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -404.4124902907614
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -9.251269870105514
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1.3491027955818813
          powers: {beta: 5, aileron: 1}
        - coefficient: 40.580932550619856
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 819.66226861128
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.24573362944312194
          powers: {beta: 3, aileron: 1}
        - coefficient: -79.39804735899321
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.6033596821143449
          powers: {beta: 5, aileron: 1}
        - coefficient: 9.429955217932623
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.052456800033105176
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.039686533897304775
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.743956107169325
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2862.954181535353
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.72045437546058
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -647.7977773255992
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -30.913584621834865
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 344.6294207139182
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 0.8802593964722987
          powers: {beta: 5, aileron: 1}
        - coefficient: 162.1096768707741
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 3679.020272204225
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.8567666495892726
          powers: {beta: 3, aileron: 1}
        - coefficient: -686.6843476189873
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -6.71215014610448
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.09661426137762252
          powers: {beta: 1, aileron: 1}
        - coefficient: -3920.0718143406602
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1.0120890366439597
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -5.272321281560997
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.48327115356931183
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.21863475483056358
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.2522436592968008
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.2048949941399334
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -81.45508759582195
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -654.2297733475016
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1768.5823259901554
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.7210424227327651
          powers: {beta: 3, aileron: 1}
        - coefficient: -38.79627949707377
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 27.32812284700893
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -57.91541278488563
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -4.695651338192363
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 79.80194964324419
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.14934740128747503
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.584912627040682
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.9411096660672894
          powers: {beta: 3, aileron: 1}
        - coefficient: -24.12462236430357
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 22.611550391987386
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -566.780610205507
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -3.910459794124061
          powers: {beta: 3, aileron: 1}
        - coefficient: 2160.987329629615
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 4.825506033628988
          powers: {beta: 5, aileron: 1}
        - coefficient: -515.9348043559182
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 303.15885890842475
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1906.6450218185307
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -142.52482012805368
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -45.707320589059506
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 65.9343859371703
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.012472094588331322
          powers: {beta: 1, aileron: 1}
        - coefficient: -6.278906366338238
          powers: {beta: 3, aileron: 1}
        - coefficient: 7.579020918192403
          powers: {beta: 5, aileron: 1}
        - coefficient: -6.185880634638028
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 4.359461421855904
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -6.112157007444479
          powers: {beta: 3, aileron: 1}
        - coefficient: 2600.155324226463
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -129.50436651075748
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 7.159273658520832
          powers: {beta: 5, aileron: 1}
        - coefficient: 189.21223268824792
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1.146739316162253
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1.4623257226335231
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 28.17511646866595
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -148.40876970924802
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1.1967442259035914
          powers: {beta: 1, aileron: 1}
        - coefficient: -282.70562340667715
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1197.7291088155873
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 6.753979278651983
          powers: {beta: 5, aileron: 1}
        - coefficient: -4.5932023142157945
          powers: {beta: 3, aileron: 1}
        - coefficient: -1712.7786273876243
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 71.0758971860913
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 3200.4594932618816
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -25.002063797024576
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 8.082283451811746
          powers: {beta: 1, aileron: 1}
        - coefficient: 85.16288209175478
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -85.42132434105397
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -11.86836666593816
          powers: {beta: 3, aileron: 1}
        - coefficient: -282.03493083261645
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -11431.774676581903
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 21863.6070173429
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1053.304429323694
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 12.429076291538571
          powers: {beta: 5, aileron: 1}
        - coefficient: -1090.8115057995308
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -3218.83468860115
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 21.47693903658777
          powers: {beta: 1, aileron: 1}
        - coefficient: -38.450946458661925
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 322.6212179132966
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1039.3700387920621
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -294.3598540070617
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.8934203157014874
          powers: {beta: 5, aileron: 1}
        - coefficient: 3904.5007892765984
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -3265.783852396564
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -16.776604492612993
          powers: {beta: 3, aileron: 1}
        - coefficient: -18933.420148220204
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -8549.15940536374
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 25825.108798353172
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 3.340382224346124
          powers: {beta: 1, aileron: 1}
        - coefficient: 5715.5030144725115
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 88.96290081121337
          powers: {beta: 3, aileron: 1}
        - coefficient: -730.6852529026477
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -100.38139620655778
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -8502.78565188851
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -96.53283346197406
          powers: {beta: 5, aileron: 1}
        - coefficient: 734.8589456765741
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3058.1267926059486
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 12094.640676357905
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -20275.347521854073
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 4913.310994042859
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
      name: CY_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.12034466334181804
          powers: {rudder: 1}
        - coefficient: -0.28506434570285777
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.1210912545934972
          powers: {rudder: 1}
        - coefficient: -0.2664179168409949
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.1262185289489408
          powers: {rudder: 1}
        - coefficient: -0.17601770510053263
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.0939790227419123
          powers: {rudder: 1}
      - - coefficient: 0.0836518618088331
          powers: {rudder: 1}
      - - coefficient: 0.05293061341587233
          powers: {rudder: 1}
      - - coefficient: 0.05555919523683996
          powers: {rudder: 1}
      - - coefficient: -0.5714628018502385
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.3190748692896993
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.4535630371697166
          powers: {beta: 4, rudder: 1}
      - - coefficient: 72.73643171971395
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.04090373853914908
          powers: {rudder: 1}
        - coefficient: 0.9464729608394817
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.7345709736191015
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.05897343104178882
          powers: {rudder: 1}
        - coefficient: 0.4435009930726175
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.4153091302187109
          powers: {beta: 2, rudder: 1}
        - coefficient: -2.7395955450222056
          powers: {beta: 4, rudder: 1}
      - - coefficient: 1814.5160070007905
          powers: {alpha: 3, rudder: 1}
        - coefficient: -2.2332429477978435
          powers: {alpha: 1, rudder: 1}
        - coefficient: -555.8520023466668
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 70.34943524483971
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.15664048971203784
          powers: {rudder: 1}
      - - coefficient: 27.440896308406586
          powers: {alpha: 1, rudder: 1}
        - coefficient: 99.87218827965827
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.6408854102949276
          powers: {rudder: 1}
        - coefficient: -22.683858001284104
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -43.07736551152731
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.8287595035412189
          powers: {beta: 2, rudder: 1}
      - - coefficient: 6.260886819417309
          powers: {rudder: 1}
        - coefficient: 41.20019464166237
          powers: {alpha: 1, rudder: 1}
        - coefficient: -6.800745132604939
          powers: {beta: 2, rudder: 1}
        - coefficient: -48.17509634073646
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 550.9703669674509
          powers: {alpha: 3, rudder: 1}
        - coefficient: -61.330764554017264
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
      blend: compact
      hold: rational
    - kind: blended
      name: CY_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - - coefficient: 0.8165294625653938
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.5943023957683409
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.427957981772309
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.7180613658659816
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.8863972768595585
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.5127114386456787
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.493374915675479
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 244.98754836865217
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 18.261179783030986
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -92.96638198869748
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 104.50730021456877
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 0.19120647378732386
          powers: {beta: 1, rudder: 1}
        - coefficient: -1910.3053039491172
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 2610.1690465278425
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: 2.893304524583941
          powers: {beta: 1, rudder: 1}
        - coefficient: 21.046689356887104
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -13.767030584568893
          powers: {beta: 3, rudder: 1}
        - coefficient: 16.850769595056352
          powers: {beta: 5, rudder: 1}
        - coefficient: -81.29200271146188
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 88.94435966714416
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -15.18218933506562
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 207.64543345156926
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -2247.8863958182055
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 6.949295452917579
          powers: {beta: 1, rudder: 1}
        - coefficient: -29.316488814701234
          powers: {beta: 3, rudder: 1}
        - coefficient: 33.5631817384566
          powers: {beta: 5, rudder: 1}
        - coefficient: -210.3403499849797
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -345.7596590870215
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 54.59459558433582
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -250.08618844693189
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 293.5062597098061
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -805.6714950347191
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 132.80046812072413
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -74.02958983745471
          powers: {beta: 3, rudder: 1}
        - coefficient: 11.807346390119438
          powers: {beta: 1, rudder: 1}
        - coefficient: 89.38369523153838
          powers: {beta: 5, rudder: 1}
        - coefficient: -268.3541691645939
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 285.3022955981471
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -356.55198700004433
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: -105.46134486294274
          powers: {beta: 3, rudder: 1}
        - coefficient: -288.1825953408384
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 5.8073986573963605
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 120.12326549978927
          powers: {beta: 5, rudder: 1}
        - coefficient: 8.525619624980433
          powers: {beta: 1, rudder: 1}
        - coefficient: 312.38936007514087
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 3913.2531142197777
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 784.1895200677582
          powers: {alpha: 2, beta: 1, rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - - coefficient: -0.8165294625653938
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.5943023957683409
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.427957981772309
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.7180613658659816
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.8863972768595585
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.5127114386456787
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.493374915675479
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -244.98754836865217
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -18.261179783030986
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 92.96638198869748
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -104.50730021456877
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -0.19120647378732386
          powers: {beta: 1, rudder: 1}
        - coefficient: 1910.3053039491172
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -2610.1690465278425
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -2.893304524583941
          powers: {beta: 1, rudder: 1}
        - coefficient: -21.046689356887104
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 13.767030584568893
          powers: {beta: 3, rudder: 1}
        - coefficient: -16.850769595056352
          powers: {beta: 5, rudder: 1}
        - coefficient: 81.29200271146188
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -88.94435966714416
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 15.18218933506562
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -207.64543345156926
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: 2247.8863958182055
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -6.949295452917579
          powers: {beta: 1, rudder: 1}
        - coefficient: 29.316488814701234
          powers: {beta: 3, rudder: 1}
        - coefficient: -33.5631817384566
          powers: {beta: 5, rudder: 1}
        - coefficient: 210.3403499849797
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 345.7596590870215
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -54.59459558433582
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 250.08618844693189
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -293.5062597098061
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 805.6714950347191
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -132.80046812072413
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 74.02958983745471
          powers: {beta: 3, rudder: 1}
        - coefficient: -11.807346390119438
          powers: {beta: 1, rudder: 1}
        - coefficient: -89.38369523153838
          powers: {beta: 5, rudder: 1}
        - coefficient: 268.3541691645939
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -285.3022955981471
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 356.55198700004433
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: 105.46134486294274
          powers: {beta: 3, rudder: 1}
        - coefficient: 288.1825953408384
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -5.8073986573963605
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -120.12326549978927
          powers: {beta: 5, rudder: 1}
        - coefficient: -8.525619624980433
          powers: {beta: 1, rudder: 1}
        - coefficient: -312.38936007514087
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -3913.2531142197777
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -784.1895200677582
          powers: {alpha: 2, beta: 1, rudder: 1}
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
      name: CY_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.2006675921166321
          powers: {rudder: 1}
        - coefficient: -0.1923613089136996
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.20617180013687425
          powers: {rudder: 1}
        - coefficient: -0.1962631034126266
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.20560612859250202
          powers: {rudder: 1}
        - coefficient: -0.21657407336819756
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.10812597681909597
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.1739407896822293
          powers: {rudder: 1}
        - coefficient: -0.574641051368693
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.11916857391097024
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.3078901289645237
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.12032446486203002
          powers: {rudder: 1}
        - coefficient: -0.28605828727608784
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.08916983120977798
          powers: {rudder: 1}
        - coefficient: -0.1294892868046727
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.06212939589145633
          powers: {rudder: 1}
        - coefficient: -0.19864009283256578
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.044977290809118116
          powers: {rudder: 1}
        - coefficient: -40.81122092139431
          powers: {alpha: 3, rudder: 1}
        - coefficient: 0.27121448880551563
          powers: {beta: 6, rudder: 1}
      - - coefficient: 0.003625386325228914
          powers: {rudder: 1}
        - coefficient: 8.508972263029733
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.6274103039120199
          powers: {beta: 6, rudder: 1}
        - coefficient: -167.3835639060978
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -0.18716802637338528
          powers: {alpha: 1, rudder: 1}
        - coefficient: -3.040722227270663
          powers: {alpha: 1, beta: 6, rudder: 1}
      - - coefficient: 0.05388094522993877
          powers: {rudder: 1}
        - coefficient: 68.77625076365719
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.17586660905954615
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.10622103225486264
          powers: {beta: 2, rudder: 1}
        - coefficient: -3.605166850015127
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -12.099127423849145
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -458.4450820807537
          powers: {alpha: 3, rudder: 1}
        - coefficient: 1370.0591355753152
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 0.159960012090407
          powers: {rudder: 1}
        - coefficient: -8.714579929776338
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.587272838126913
          powers: {beta: 2, rudder: 1}
        - coefficient: 42.572571646078934
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.9393505209135875
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -8.258440262689257
          powers: {alpha: 1, rudder: 1}
        - coefficient: -46.554297473478606
          powers: {alpha: 2, rudder: 1}
        - coefficient: 26.27877673701591
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 73.26338956047994
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.16482572173751944
          powers: {rudder: 1}
        - coefficient: 0.7451085215224877
          powers: {beta: 2, rudder: 1}
      - - coefficient: -2.08560859652367
          powers: {rudder: 1}
        - coefficient: 7.078620234085003
          powers: {beta: 2, rudder: 1}
        - coefficient: -13.425564409748727
          powers: {alpha: 1, rudder: 1}
        - coefficient: 44.04118867464372
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.607178640172351
          powers: {beta: 4, rudder: 1}
        - coefficient: 46.91959465784662
          powers: {alpha: 2, rudder: 1}
        - coefficient: -57.19287572089262
          powers: {alpha: 2, beta: 2, rudder: 1}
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
      name: CY_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.13785284699614203
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.13703155366061004
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.11171315860403729
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.09184645780616729
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.15755148857971096
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.10308260930574561
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.09540876700851172
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.08462274027839138
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.24015719101393096
          powers: {beta: 3, rudder: 1}
      - - coefficient: -1.3296083127274088
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -10.650704576558212
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -68.32425266038649
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 264.654754277581
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -162.94994117211252
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 8.7581589122637
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.4326988676992353
          powers: {beta: 1, rudder: 1}
        - coefficient: -6.303484064228802
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 2.2155483403109275
          powers: {beta: 3, rudder: 1}
        - coefficient: -2.7332129037703043
          powers: {beta: 5, rudder: 1}
        - coefficient: 10.814665749213601
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -2.142226490064694
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -19.638905629786723
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -56.4999457321724
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -1.3618923956004987
          powers: {beta: 1, rudder: 1}
        - coefficient: 5.52513819339675
          powers: {beta: 3, rudder: 1}
        - coefficient: -6.2268533915609385
          powers: {beta: 5, rudder: 1}
        - coefficient: 115.3375424122731
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -7.462692415544569
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 39.60606762954264
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -53.11567744403664
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -2.5495554655303017
          powers: {beta: 1, rudder: 1}
        - coefficient: 12.608917552514278
          powers: {beta: 3, rudder: 1}
        - coefficient: -14.382517154801107
          powers: {beta: 5, rudder: 1}
        - coefficient: -5.531878945835117
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -15.205774795461748
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 45.801966734264695
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 237.74881663740132
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -111.48201568852679
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: -7.2361623432446835
          powers: {beta: 1, rudder: 1}
        - coefficient: 25.3851066294376
          powers: {beta: 3, rudder: 1}
        - coefficient: -17.538486442497177
          powers: {beta: 5, rudder: 1}
        - coefficient: -36.490649918120006
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 84.62913942192571
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 20.82878567111341
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -540.8734458532593
          powers: {alpha: 3, beta: 5, rudder: 1}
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
      name: CY_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.13785284699614203
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.13703155366061004
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.11171315860403729
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.09184645780616729
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.15755148857971096
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.10308260930574561
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.09540876700851172
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.08462274027839138
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.24015719101393096
          powers: {beta: 3, rudder: 1}
      - - coefficient: 1.3296083127274088
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 10.650704576558212
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 68.32425266038649
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -264.654754277581
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 162.94994117211252
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -8.7581589122637
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.4326988676992353
          powers: {beta: 1, rudder: 1}
        - coefficient: 6.303484064228802
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -2.2155483403109275
          powers: {beta: 3, rudder: 1}
        - coefficient: 2.7332129037703043
          powers: {beta: 5, rudder: 1}
        - coefficient: -10.814665749213601
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 2.142226490064694
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 19.638905629786723
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 56.4999457321724
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: 1.3618923956004987
          powers: {beta: 1, rudder: 1}
        - coefficient: -5.52513819339675
          powers: {beta: 3, rudder: 1}
        - coefficient: 6.2268533915609385
          powers: {beta: 5, rudder: 1}
        - coefficient: -115.3375424122731
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 7.462692415544569
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -39.60606762954264
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 53.11567744403664
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 2.5495554655303017
          powers: {beta: 1, rudder: 1}
        - coefficient: -12.608917552514278
          powers: {beta: 3, rudder: 1}
        - coefficient: 14.382517154801107
          powers: {beta: 5, rudder: 1}
        - coefficient: 5.531878945835117
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 15.205774795461748
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -45.801966734264695
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -237.74881663740132
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 111.48201568852679
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: 7.2361623432446835
          powers: {beta: 1, rudder: 1}
        - coefficient: -25.3851066294376
          powers: {beta: 3, rudder: 1}
        - coefficient: 17.538486442497177
          powers: {beta: 5, rudder: 1}
        - coefficient: 36.490649918120006
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -84.62913942192571
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -20.82878567111341
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 540.8734458532593
          powers: {alpha: 3, beta: 5, rudder: 1}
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
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988, 0.6981317007977318, 0.9599310885968813, 1.2217304763960306, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -2.323925309535157
          powers: {alpha: 2}
        - coefficient: 0.4088690160315954
          powers: {}
        - coefficient: -4.884923418539904
          powers: {alpha: 1}
        - coefficient: -0.07107109154141414
          powers: {beta: 6}
        - coefficient: -0.8368477908731713
          powers: {beta: 2}
        - coefficient: -573.4132846082342
          powers: {alpha: 3, beta: 4}
        - coefficient: 1.1947600976310007
          powers: {beta: 4}
        - coefficient: 2.9560753306860357
          powers: {alpha: 1, beta: 2}
        - coefficient: 312.21309751652853
          powers: {alpha: 3, beta: 2}
      - - coefficient: -5.118116483369352
          powers: {alpha: 1}
        - coefficient: -0.2031435552574301
          powers: {}
        - coefficient: 7.945086967217586
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.04982216298562389
          powers: {beta: 6}
        - coefficient: -0.2465087750626859
          powers: {beta: 2}
        - coefficient: -8.940824256457933
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.7662037061965548
          powers: {beta: 4}
        - coefficient: -69.66934043913402
          powers: {alpha: 2, beta: 2}
        - coefficient: 2186.729964586187
          powers: {alpha: 3, beta: 4}
        - coefficient: 4.070814983803586
          powers: {alpha: 2}
        - coefficient: 49.250809599167134
          powers: {alpha: 3}
        - coefficient: -1147.631227119911
          powers: {alpha: 3, beta: 2}
        - coefficient: 138.14526115034462
          powers: {alpha: 2, beta: 4}
      - - coefficient: -0.5435379191414541
          powers: {}
        - coefficient: -4.666901452546471
          powers: {alpha: 1}
        - coefficient: 0.652967018775923
          powers: {beta: 4}
        - coefficient: 3.0353022767996762
          powers: {alpha: 1, beta: 2}
        - coefficient: 2.1530665289292164
          powers: {alpha: 2}
        - coefficient: 0.05119818703409219
          powers: {beta: 2}
        - coefficient: 1.3166413682502718
          powers: {alpha: 1, beta: 4}
      - - coefficient: -0.700671405238368
          powers: {}
        - coefficient: -4.532656578827816
          powers: {alpha: 1}
        - coefficient: 0.21909549153443192
          powers: {beta: 2}
        - coefficient: 7.779917621555407
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.564227602116869
          powers: {beta: 4}
        - coefficient: -7.573542864058192
          powers: {alpha: 1, beta: 4}
        - coefficient: 9.815856330263275
          powers: {alpha: 2}
        - coefficient: -141.49889127892175
          powers: {alpha: 2, beta: 6}
        - coefficient: -34.825944554743494
          powers: {alpha: 3}
        - coefficient: -2231.936933426612
          powers: {alpha: 3, beta: 2}
      - - coefficient: -0.8470617167535941
          powers: {}
        - coefficient: 0.5404264384244343
          powers: {beta: 2}
        - coefficient: -3.411307741008685
          powers: {alpha: 1}
        - coefficient: 16.46201662861934
          powers: {alpha: 2}
        - coefficient: 4.081983622076754
          powers: {alpha: 1, beta: 2}
        - coefficient: -5.73357884782106
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.143037676598391
          powers: {beta: 4}
        - coefficient: 135.85015675796026
          powers: {alpha: 2, beta: 2}
        - coefficient: -199.87625169321691
          powers: {alpha: 2, beta: 4}
        - coefficient: 117.44463739302564
          powers: {alpha: 3}
      - - coefficient: -0.9337808495458843
          powers: {}
        - coefficient: 0.6347969020148108
          powers: {beta: 2}
        - coefficient: -1.6220726315175875
          powers: {alpha: 1}
        - coefficient: 14.1898947678831
          powers: {alpha: 2}
        - coefficient: -125.52922400957772
          powers: {alpha: 3}
        - coefficient: -36.486838337419314
          powers: {alpha: 2, beta: 2}
        - coefficient: -11.597077267189997
          powers: {alpha: 2, beta: 4}
      - - coefficient: -0.9837452275031348
          powers: {}
        - coefficient: 0.6209805498817991
          powers: {beta: 2}
        - coefficient: -1.399628662737741
          powers: {alpha: 1}
        - coefficient: -0.7322075905699302
          powers: {alpha: 1, beta: 2}
      - - coefficient: -1.0299149137241022
          powers: {}
        - coefficient: 0.604510327626711
          powers: {beta: 2}
        - coefficient: -1.2173661419347375
          powers: {alpha: 1}
        - coefficient: 40.71940979431514
          powers: {alpha: 2, beta: 2}
      - - coefficient: -1.0935724054681242
          powers: {}
        - coefficient: 0.6223037178978215
          powers: {beta: 2}
        - coefficient: -1.2565606480695166
          powers: {alpha: 1}
        - coefficient: 0.7826851701585061
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.32618111776283243
          powers: {alpha: 2}
        - coefficient: -28.02680818879679
          powers: {alpha: 2, beta: 2}
      - - coefficient: -1.2298616758498282
          powers: {}
        - coefficient: 0.7294384560344478
          powers: {beta: 2}
        - coefficient: -1.5545126273812617
          powers: {alpha: 1}
        - coefficient: 1.5501581988505029
          powers: {alpha: 1, beta: 2}
        - coefficient: 34.807250819335046
          powers: {alpha: 2, beta: 2}
        - coefficient: 18.630204528913193
          powers: {alpha: 3}
        - coefficient: -3.468233808375234
          powers: {alpha: 2}
        - coefficient: -120.89720037729248
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.01371883463074998
          powers: {beta: 4}
        - coefficient: 0.009250084164866603
          powers: {beta: 6}
        - coefficient: 0.10656965104035622
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.0718557180047637
          powers: {alpha: 1, beta: 6}
        - coefficient: -10.912096680608409
          powers: {alpha: 2, beta: 4}
        - coefficient: 7.35757862907386
          powers: {alpha: 2, beta: 6}
        - coefficient: -59.51914776174345
          powers: {alpha: 3, beta: 4}
        - coefficient: 40.13156441809162
          powers: {alpha: 3, beta: 6}
        - coefficient: -7.151374994365823e-16
          powers: {beta: 1}
        - coefficient: -3.7680984496779335e-15
          powers: {beta: 5}
        - coefficient: 3.681007941889978e-15
          powers: {beta: 3}
        - coefficient: -1.2975941621954756e-11
          powers: {alpha: 2, beta: 3}
        - coefficient: 1.791027366596516e-11
          powers: {alpha: 2, beta: 5}
        - coefficient: 1.759524149927607e-12
          powers: {alpha: 2, beta: 1}
      - - coefficient: -1.3832384616110907
          powers: {}
        - coefficient: 0.9591073492980954
          powers: {beta: 2}
        - coefficient: -1.3612481052442822
          powers: {alpha: 1}
        - coefficient: 2.0348420584496854
          powers: {alpha: 1, beta: 2}
        - coefficient: 6.139202853527807
          powers: {alpha: 2}
        - coefficient: -27.916611788554587
          powers: {alpha: 2, beta: 2}
        - coefficient: 55.70565304135985
          powers: {alpha: 3, beta: 2}
      - - coefficient: -1.5862333060983689
          powers: {}
        - coefficient: 1.1330195295014451
          powers: {beta: 2}
        - coefficient: -0.9877475976692954
          powers: {alpha: 1}
        - coefficient: -1.9893078777728295
          powers: {alpha: 2}
        - coefficient: 0.34878041161372525
          powers: {alpha: 1, beta: 2}
        - coefficient: 6.7047882026793735
          powers: {alpha: 2, beta: 2}
        - coefficient: -58.55459443130025
          powers: {alpha: 3, beta: 2}
        - coefficient: 16.790083438217327
          powers: {alpha: 3}
        - coefficient: -0.023116686861295213
          powers: {beta: 4}
        - coefficient: 0.015586776951700876
          powers: {beta: 6}
        - coefficient: -0.012132105485940604
          powers: {alpha: 1, beta: 4}
        - coefficient: -2.8533272662284124
          powers: {alpha: 2, beta: 4}
        - coefficient: 19.786730897679845
          powers: {alpha: 3, beta: 4}
        - coefficient: 0.008177949235063075
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.923798700268449
          powers: {alpha: 2, beta: 6}
        - coefficient: -13.341650741130671
          powers: {alpha: 3, beta: 6}
        - coefficient: 5.391551020447587e-11
          powers: {beta: 3}
        - coefficient: -6.78253497886516e-11
          powers: {beta: 5}
        - coefficient: 5.27402955769053e-05
          powers: {beta: 1}
        - coefficient: -0.06153240465531581
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.721630767819312e-08
          powers: {alpha: 2, beta: 3}
        - coefficient: 2.1658486716117653e-08
          powers: {alpha: 2, beta: 5}
      - - coefficient: -1.793137387960253
          powers: {}
        - coefficient: 1.0874024455918099
          powers: {beta: 2}
        - coefficient: -0.49978088694826267
          powers: {alpha: 1}
        - coefficient: -0.9134922129085059
          powers: {alpha: 1, beta: 2}
        - coefficient: 2.8504697545683304
          powers: {alpha: 2}
        - coefficient: -8.85358083736307
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.20829154564933994
          powers: {alpha: 3}
        - coefficient: -9.516394254230395
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.18465183520324982
          powers: {alpha: 3, beta: 1}
        - coefficient: 0.177465174557454
          powers: {alpha: 2, beta: 1}
        - coefficient: -3.431095782579373e-05
          powers: {beta: 1}
        - coefficient: -0.026070927616440857
          powers: {beta: 4}
        - coefficient: 0.010493771911167165
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.017578483554108282
          powers: {beta: 6}
        - coefficient: 0.03972808073598133
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.2016407394442368
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.026787251021459704
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.1360795518955057
          powers: {alpha: 2, beta: 6}
        - coefficient: -5.353194983167134
          powers: {alpha: 3, beta: 4}
        - coefficient: 3.6093249039807445
          powers: {alpha: 3, beta: 6}
        - coefficient: 1.2346960889495108e-10
          powers: {beta: 3}
        - coefficient: -1.5532724919491395e-10
          powers: {beta: 5}
      - - coefficient: -1.88107404127374
          powers: {}
        - coefficient: -1.6637796850520368
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.6157800713035272
          powers: {beta: 2}
        - coefficient: -0.4859058705448894
          powers: {alpha: 1}
        - coefficient: 0.015080848391377927
          powers: {beta: 1}
        - coefficient: 0.14846743178980518
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.8762391913788488
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.9161346965811508
          powers: {alpha: 3}
        - coefficient: -1.9254693562108598
          powers: {alpha: 3, beta: 1}
        - coefficient: -1.0929100591735008
          powers: {alpha: 2}
        - coefficient: -0.3747730650752193
          powers: {alpha: 2, beta: 1}
        - coefficient: -0.013983255712317727
          powers: {beta: 4}
        - coefficient: 0.02335554819709095
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.00942841674200213
          powers: {beta: 6}
        - coefficient: -9.896182434958499
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.015746962494560382
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.22596305242386605
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.15240970491273195
          powers: {alpha: 2, beta: 6}
        - coefficient: -4.5492017808449905
          powers: {alpha: 3, beta: 4}
        - coefficient: 3.0676609939253154
          powers: {alpha: 3, beta: 6}
        - coefficient: -1.4360624275415014e-11
          powers: {beta: 3}
        - coefficient: 1.8064045911434046e-11
          powers: {beta: 5}
      - - coefficient: -1.969831298445602
          powers: {}
        - coefficient: -2.407827991065537
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.11290871142222085
          powers: {alpha: 1}
        - coefficient: 0.03612953663346183
          powers: {beta: 1}
        - coefficient: 0.046207154576573234
          powers: {beta: 2}
        - coefficient: 2.439173401080334
          powers: {alpha: 2}
        - coefficient: 0.20119168387667766
          powers: {alpha: 2, beta: 1}
        - coefficient: 22.104001796104935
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.17400478093936364
          powers: {elevator: 1}
        - coefficient: -2.4131501946903744
          powers: {beta: 5, elevator: 1}
        - coefficient: -8.46697787439185
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.6347726204323267
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 6.683580107162477
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.7453784527454446
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 45.198881368019144
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.12169809301936119
          powers: {alpha: 1, elevator: 1}
        - coefficient: 28.233626220338053
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -305.2506639317121
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.2087975621378507
          powers: {beta: 1, elevator: 1}
        - coefficient: 1.0906294968518515
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -215.13599746188845
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 1.6715955347400213
          powers: {beta: 3, elevator: 1}
        - coefficient: 24.807524353682197
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 1549.9426501410542
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -427.5016434423096
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -130.44647521240404
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 0.2982907701142637
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.1463484704274036
          powers: {beta: 4, elevator: 1}
        - coefficient: 97.74909709028499
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.966307235280551
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.10242530988964163
          powers: {elevator: 1}
        - coefficient: 1.148141156516476
          powers: {alpha: 1, elevator: 1}
        - coefficient: 705.0220344750896
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -1.8383372291819036
          powers: {beta: 5, elevator: 1}
        - coefficient: -17.242114345165756
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -140.22351361842698
          powers: {alpha: 3, elevator: 1}
        - coefficient: -20.042632997540004
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -47.77908458556491
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -2.709054026990643
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -218.36934505448184
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 8.62346695851855
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 0.8532246605644941
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.10927104958162834
          powers: {beta: 1, elevator: 1}
        - coefficient: -8.618371916585836
          powers: {alpha: 2, elevator: 1}
        - coefficient: -46.507805357311554
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 19.8826806298169
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 2.352769921765331
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 105.2642520423293
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.22005281911011945
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.8348144906318183
          powers: {beta: 4, elevator: 1}
        - coefficient: 178.0532724370016
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 4.972984230946751
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.008829480395233654
          powers: {elevator: 1}
        - coefficient: 0.0020945426104707152
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.2988561105769217
          powers: {beta: 4, elevator: 1}
        - coefficient: -10.267525277641969
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.5328246335537015
          powers: {alpha: 1, elevator: 1}
        - coefficient: 7.945645935652651
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.11844812794238688
          powers: {beta: 3, elevator: 1}
        - coefficient: 41.41734071555727
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.34565438439132845
          powers: {beta: 2, elevator: 1}
        - coefficient: -97.58859130412326
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -2115.6147058879865
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -0.03140084975271434
          powers: {beta: 1, elevator: 1}
        - coefficient: 20.978481090985245
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -163.24129375342852
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 16.29998272178761
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -9.584283031038943
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 221.14160357276435
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -151.47952161185069
          powers: {alpha: 3, elevator: 1}
        - coefficient: -83.02606192531721
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 2194.445218401275
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 300.5610462278387
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -1.0060138423424625
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: -0.05297872666033346
          powers: {elevator: 1}
        - coefficient: -0.005856471539147622
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.32715372138619
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.4615253947078574
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.022797151564911772
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.635215483782817
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 9.254013343536453
          powers: {alpha: 2, elevator: 1}
        - coefficient: 341.9078625218646
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 156.05601589280363
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 33.416597769844756
          powers: {alpha: 3, elevator: 1}
        - coefficient: -314.1563697009543
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -4.041832311978064
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -61.13664204245586
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -1210.459958963354
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 22.863409645407877
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -13.933140230098891
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -0.05439186901532565
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.00306997563366942
          powers: {beta: 3, elevator: 1}
        - coefficient: 74.8970595889135
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.8593076069374314
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -40.07856100566491
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1255.9222641734175
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -0.040817573837279214
          powers: {elevator: 1}
        - coefficient: -12.843339754449044
          powers: {alpha: 2, elevator: 1}
        - coefficient: 34.89108409173432
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 16.23848220804929
          powers: {alpha: 3, elevator: 1}
        - coefficient: -72.04940671807168
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 344.501429048455
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.024312088768671084
          powers: {beta: 2, elevator: 1}
        - coefficient: -333.469275448689
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.11590467837890416
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.8935582764397526
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -0.023374398697268425
          powers: {alpha: 2, beta: 1, elevator: 1}
      - - coefficient: -0.1233249290892083
          powers: {elevator: 1}
        - coefficient: -1.3142612622386622
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.5432273875537723
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.8134919365810259
          powers: {beta: 4, elevator: 1}
        - coefficient: 5.093843239875347
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -7.867660586425494
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 3.17316249938665
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.599125483355628
          powers: {alpha: 3, elevator: 1}
        - coefficient: 452.82916908574066
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -35.12700029973292
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 64.76499848963995
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 2.7464518328875056
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.05147954146347261
          powers: {beta: 6, elevator: 1}
        - coefficient: 25.96445332290614
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -1369.5572288424887
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 392.47470330929696
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -9.239473885205127e-14
          powers: {beta: 3, elevator: 1}
        - coefficient: -1.3252495740553984e-05
          powers: {beta: 1, elevator: 1}
        - coefficient: 1.1412657318804237e-13
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.0066163816779248865
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 5.437285841945404e-10
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -4.404845331265423e-10
          powers: {alpha: 2, beta: 3, elevator: 1}
      - - coefficient: -0.2655895803670663
          powers: {elevator: 1}
        - coefficient: -1.145438481158782
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.8594735217014505
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.3208605155652162
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.2994597126012533
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 6.201975342878591
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 4.490435097228231
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -12.11454043256657
          powers: {alpha: 3, elevator: 1}
        - coefficient: -12.953555596773485
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -5.074890939915501
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1394.618888560621
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 0.08729841504742053
          powers: {beta: 6, elevator: 1}
        - coefficient: -532.575488608979
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 15.674562554840518
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.3481716081130936
          powers: {elevator: 1}
        - coefficient: -11.661470903512178
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.3593191159561195
          powers: {alpha: 1, elevator: 1}
        - coefficient: 192.7521516927165
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 1.3072635763141824
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.4483244251519656
          powers: {beta: 4, elevator: 1}
        - coefficient: 11.098588349013093
          powers: {alpha: 2, elevator: 1}
        - coefficient: 2.8679538336073285
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -32.47717548817662
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.3567872641009438
          powers: {elevator: 1}
        - coefficient: 0.2511013092434087
          powers: {beta: 6, elevator: 1}
        - coefficient: 1.4810413684056616
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 1.4324463760188897
          powers: {beta: 2, elevator: 1}
        - coefficient: 312.23151040086174
          powers: {alpha: 3, elevator: 1}
        - coefficient: -3.5740362340561576
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.74072403142865
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1093.3408598495514
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -8.84316158354981
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -8.449894427140213
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 15.726897890127274
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 1.095624867291024
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.22196596295756013
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.034512855846804906
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1151.8539152757837
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -31.05337110300971
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.008431993478786877
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.0002099264380986611
          powers: {beta: 1, elevator: 1}
        - coefficient: -1668.7695398702915
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 41.839750867321676
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -6.25267754047475e-10
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 1.0601196570900502e-08
          powers: {alpha: 2, beta: 3, elevator: 1}
      - - coefficient: -4.677413008117528
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.270441541049341
          powers: {elevator: 1}
        - coefficient: 2.881909790752001
          powers: {alpha: 1, elevator: 1}
        - coefficient: -10.445238607876968
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 6.035230310364918
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.352141779949962
          powers: {beta: 2, elevator: 1}
        - coefficient: -5.095082323378875
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -6.064408633321593
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.024267857491349454
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.35646489894654315
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -143.57279647018046
          powers: {alpha: 3, elevator: 1}
        - coefficient: -39.95581995935461
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 344.31875927619734
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.8649407547565733
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.35310894770572254
          powers: {beta: 6, elevator: 1}
        - coefficient: -26.14479589017892
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.026485785546336744
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 56.88288857277328
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -20.730209649142587
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 297.97084988172776
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 2.6764210832499368e-09
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -3.3887488500747e-09
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: 0.5058340913538166
          powers: {beta: 6, elevator: 1}
        - coefficient: 4.597434219525746
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.976648195583272
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.1731823978214538
          powers: {elevator: 1}
        - coefficient: 8.47480348211291
          powers: {alpha: 2, elevator: 1}
        - coefficient: -6.5914052538747985
          powers: {beta: 4, elevator: 1}
        - coefficient: -30.12667284992318
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -22.65671956205616
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.07747295034534017
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.508703881797195
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.647630464695805
          powers: {beta: 2, elevator: 1}
        - coefficient: 14.860426252644805
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -129.53915059723926
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.5345025512549672
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -17.583449758438963
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 2.114055134498141
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 108.68213689602017
          powers: {alpha: 3, elevator: 1}
        - coefficient: -82.63254577723211
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -40.06338517582119
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 194.90915075003434
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 1.8097779872274446e-11
          powers: {beta: 3, elevator: 1}
        - coefficient: 5.922253681165613e-13
          powers: {beta: 5, elevator: 1}
      - - coefficient: 1.182297833786782
          powers: {elevator: 1}
        - coefficient: -9.183531933205584
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.995254317292822
          powers: {alpha: 1, elevator: 1}
        - coefficient: -23.97658365005431
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 20.216894686270944
          powers: {alpha: 2, elevator: 1}
        - coefficient: -11.599125455391787
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.073732235090378
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.16093848384584675
          powers: {beta: 1, elevator: 1}
        - coefficient: -42.39867032031311
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.3237029486643326
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -22.82230933345562
          powers: {alpha: 3, elevator: 1}
        - coefficient: 579.9093873311374
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -2.882786486644086
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.6924914616114937
          powers: {beta: 6, elevator: 1}
        - coefficient: -29.15838262760478
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -6.474741967514843
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -651.7019809584957
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 1.8316544676391582
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 14.238062231086547
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -120.59379212627555
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -6.819193421593166e-10
          powers: {beta: 3, elevator: 1}
        - coefficient: 6.61399494181333e-10
          powers: {beta: 5, elevator: 1}
      - - coefficient: 2.722923570985657
          powers: {elevator: 1}
        - coefficient: -13.250083987937886
          powers: {beta: 4, elevator: 1}
        - coefficient: 9.918091544952722
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.103240054865135
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.16682791557291693
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.697368702568481
          powers: {beta: 2, elevator: 1}
        - coefficient: -12.122545543041545
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -16.731278299877403
          powers: {alpha: 2, elevator: 1}
        - coefficient: -21.954593291438318
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 29.802082551783794
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 1.0023991662689604
          powers: {beta: 6, elevator: 1}
        - coefficient: -887.7931129194858
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.020504501161954816
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 35.808603462608545
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1301.1525744320281
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 231.7811170777966
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 8.640139404638758
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -131.1044814616672
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 131.68939189426126
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 8.746977228899997
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 1.0457683514187706e-06
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 9.044393652428543e-08
          powers: {alpha: 1, beta: 5, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.22791078963208158
          powers: {elevator: 1}
        - coefficient: 1.1530023169649763
          powers: {beta: 4, elevator: 1}
        - coefficient: 147.8757954580474
          powers: {alpha: 3, elevator: 1}
        - coefficient: -673.7302873379433
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -3194.9836331778265
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 1.3448904853097152
          powers: {alpha: 1, elevator: 1}
        - coefficient: 764.9721209338021
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 258.7366646619269
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -38.85006389869218
          powers: {alpha: 2, elevator: 1}
        - coefficient: -75.34694609382028
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -1.9125416348943507
          powers: {beta: 3, elevator: 1}
        - coefficient: 2.8498058706403575
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.2141657377448669
          powers: {beta: 1, elevator: 1}
        - coefficient: 84.03532413699021
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -23.138291775391192
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 269.44131579479523
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -23.646150923434323
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 25.388669352652688
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 2.8160800674753017
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 3143.915913061117
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -904.5216433497795
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -5.808986705881947
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.2751172738631714
          powers: {elevator: 1}
        - coefficient: -1.5992775217554969
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.10259129334894
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.5907854336295892
          powers: {beta: 5, elevator: 1}
        - coefficient: 67.87172529823516
          powers: {alpha: 3, elevator: 1}
        - coefficient: -135.33270681360204
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.5852695025480888
          powers: {beta: 3, elevator: 1}
        - coefficient: 39.34452031725257
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.5527401165175472
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 67.5925912951245
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -5.48739101731009
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -48.1191291341292
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 17.494768260839923
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.03836955617766248
          powers: {beta: 1, elevator: 1}
        - coefficient: 137.629332063647
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -344.1175732536978
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 19.93591649195993
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -0.18831945031266822
          powers: {beta: 2, elevator: 1}
        - coefficient: 15.17458212077814
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -18.100967703485054
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -159.52298582927799
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 47.47855141737629
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.3682379851900108
          powers: {elevator: 1}
        - coefficient: 0.16391974238466428
          powers: {beta: 4, elevator: 1}
        - coefficient: 14.07879520141912
          powers: {alpha: 2, elevator: 1}
        - coefficient: -57.99380655411767
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 28.644126806747526
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 7.796091972398392
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -132.1393937157182
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 141.39911621770077
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.4519680511078039
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.038444019757785164
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.23485395915774546
          powers: {beta: 3, elevator: 1}
        - coefficient: 3215.911349915778
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 14194.476307898844
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 246.6766760305392
          powers: {alpha: 3, elevator: 1}
        - coefficient: -122.4784705456565
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 4.203153040061961
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.1969876331970506
          powers: {beta: 2, elevator: 1}
        - coefficient: 274.86025331920706
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -7472.628402604855
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -50.51736724834862
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -15.635302014740924
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -3870.861801327934
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -0.30049214030917865
          powers: {elevator: 1}
        - coefficient: 1.1818418297096673
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.234857637960953
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.39980234291374495
          powers: {beta: 4, elevator: 1}
        - coefficient: 405.25303820676226
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -20.370136861857326
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -23.100820451553197
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1234.8004670733658
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -14.699845076503573
          powers: {alpha: 2, elevator: 1}
        - coefficient: 46.00633794425135
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -205.60016765730654
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.06115938914813887
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.17125544143035704
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.15394662852596264
          powers: {beta: 2, elevator: 1}
        - coefficient: 118.12246684579608
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.351512658204443
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2611.234189313409
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -13.013735221730645
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -2.120845866645496
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 152.2850948442452
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -698.2383028302274
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 0.9682219766873015
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: -0.22894023657532822
          powers: {elevator: 1}
        - coefficient: 0.6222909204768354
          powers: {alpha: 1, elevator: 1}
        - coefficient: -105.96371071844892
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.12423154837679071
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -34.267462445581714
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 72.2836180181291
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 16.143488189934995
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.1500220150198514
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.25085047753545525
          powers: {beta: 4, elevator: 1}
        - coefficient: 17.683487210656438
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.14079338065645794
          powers: {elevator: 1}
        - coefficient: 1.0728324214473461
          powers: {alpha: 1, elevator: 1}
        - coefficient: 9.443697387621322
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -1.648735162904235
          powers: {alpha: 2, elevator: 1}
        - coefficient: 22.968051847255776
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.9863003359308933
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 63.4493459232294
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.07555995136901215
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.4357782389481685
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.7815073889024158
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -38.30971710763122
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.14118157575653115
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.004533953899852882
          powers: {beta: 1, elevator: 1}
        - coefficient: -849.1064244388981
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 1529.045495660687
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.8888407787881334
          powers: {beta: 4, elevator: 1}
        - coefficient: 4.224367930447356
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.4503927482288414
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 8.035750615121376
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 263.30653041362035
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 1.3797006797521922e-07
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 3.5315484858458554e-12
          powers: {beta: 3, elevator: 1}
      - - coefficient: 2.4920160286457116
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.08699785816255724
          powers: {beta: 6, elevator: 1}
        - coefficient: -2.240591061677811
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 9.409957518534892
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.6531184750549616
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.028821176434400735
          powers: {elevator: 1}
        - coefficient: -15.501416488032474
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.7051620319453704
          powers: {beta: 4, elevator: 1}
        - coefficient: -103.34626626306452
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -42.45505585546159
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 30.129483918056096
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.021803384927388383
          powers: {beta: 1, elevator: 1}
        - coefficient: 88.00772854724315
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.07934515963444236
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -683.233807696951
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 267.16089280328873
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -301.79291464740095
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.5605956479131898
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 9.195947528468906
          powers: {alpha: 3, elevator: 1}
        - coefficient: -6.916608030647094
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -5.366346265298158e-13
          powers: {beta: 3, elevator: 1}
        - coefficient: 5.106240662634511e-10
          powers: {alpha: 1, beta: 3, elevator: 1}
      - - coefficient: 0.21543978711665995
          powers: {elevator: 1}
        - coefficient: 2.314527200927367
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 27.269215972432924
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -1.9064641357624634
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.9826252408011819
          powers: {alpha: 1, elevator: 1}
        - coefficient: -9.367773969583935
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -21.42338490065452
          powers: {alpha: 2, elevator: 1}
        - coefficient: 57.9613354973372
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 4.468836757176562
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.023826111169943504
          powers: {beta: 1, elevator: 1}
      - - coefficient: -0.4835718478638684
          powers: {beta: 6, elevator: 1}
        - coefficient: 0.24148248637098527
          powers: {elevator: 1}
        - coefficient: -2.6481542708315216
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -2.330606028437588
          powers: {beta: 2, elevator: 1}
        - coefficient: 6.940642442179955
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.720233421484717
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.028951302707178835
          powers: {beta: 1, elevator: 1}
        - coefficient: 12.545727696352019
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -549.3510642697177
          powers: {alpha: 3, elevator: 1}
        - coefficient: 19.15086320559825
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.09899216016102347
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -1.8394100646508422
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 2972.708006525302
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 0.12726182393659938
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.5511607664032998
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 1863.6208670078663
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -1888.37744299552
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -32.62169306653002
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 73.47802452736074
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -105.5413776152662
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -7.695203495322217e-05
          powers: {beta: 5, elevator: 1}
        - coefficient: 5.700197469267032e-11
          powers: {beta: 3, elevator: 1}
      - - coefficient: -0.7564820000769432
          powers: {beta: 6, elevator: 1}
        - coefficient: -4.019708160819145
          powers: {alpha: 1, elevator: 1}
        - coefficient: 24.780544608181735
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2.0999321449299737
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.17068750342665304
          powers: {elevator: 1}
        - coefficient: -38.16443890538339
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -2.7595314794791
          powers: {beta: 2, elevator: 1}
        - coefficient: 9.859554597081493
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.07657228961593021
          powers: {beta: 1, elevator: 1}
        - coefficient: 8.015729608973755
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 235.1326187612307
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.5987782278886019
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 502.54588802164864
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.3183997023657067
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -1609.8460166152422
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 5.825160028414459
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.042709067918778
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.22808227998571362
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.9517240842410885
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 0.0004744284993516016
          powers: {beta: 5, elevator: 1}
        - coefficient: -14.224291277756516
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 35.96338172527157
          powers: {alpha: 3, beta: 1, elevator: 1}
      - - coefficient: -7.868827295144606
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.0802985053502605
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.5185478871151441
          powers: {elevator: 1}
        - coefficient: 3.0231322383001644
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -20.782121802142157
          powers: {alpha: 2, elevator: 1}
        - coefficient: -28.106321602586906
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 51.09153954413639
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 14.302975165436091
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.17168810015517852
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.190341352428162
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.9657662237559064
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -47.256947828275415
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -146.34410135770943
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.7484798927628746
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.041215876785436006
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.7415573190704082
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 42.92256665390207
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 743.417479715591
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -1258.9529838004516
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.30871952245019085
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -3.916083329854181
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 124.10790078745569
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -2.266058859707285
          powers: {elevator: 1}
        - coefficient: 18.934887246372448
          powers: {beta: 4, elevator: 1}
        - coefficient: -15.973712913619934
          powers: {alpha: 1, elevator: 1}
        - coefficient: 24.362008977173105
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -43.14378632964056
          powers: {alpha: 2, elevator: 1}
        - coefficient: 34.913638563406415
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.34180857736481596
          powers: {beta: 1, elevator: 1}
        - coefficient: 37.330964106644714
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.6873002718179076
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.6965588772147908
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -1296.7748013144478
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -44.97898462232694
          powers: {alpha: 3, elevator: 1}
        - coefficient: 2.4166829608050646
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 43.339079276268464
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2306.5203905894805
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -1.4338643085245533
          powers: {beta: 6, elevator: 1}
        - coefficient: -22.784104616356476
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 4.801722438197779
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.1577356424346053
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.8767414962708986
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 60.24511777997109
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 0.7814371372715985
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -5.127822773573305
          powers: {elevator: 1}
        - coefficient: 26.486409440233228
          powers: {beta: 4, elevator: 1}
        - coefficient: -18.50914088481494
          powers: {alpha: 1, elevator: 1}
        - coefficient: 47.32246695366854
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 3.6783234219490533
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.3610960656609653
          powers: {beta: 1, elevator: 1}
        - coefficient: 205.67592057127706
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 52.84087171468871
          powers: {alpha: 2, elevator: 1}
        - coefficient: 18.796224713871148
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -511.3884407420258
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.21711986580373824
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.0030843464958554
          powers: {beta: 6, elevator: 1}
        - coefficient: -60.2590827848992
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -0.022201102639921894
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -2581.985686796637
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 11.878993779210418
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.9790806200807713
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -15.842874877109548
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 1332.6032291520003
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -4.0045242305339475
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -4.179544647619721
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 0.008602671360665086
          powers: {beta: 3, elevator: 1}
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
      name: CZ_elevator-10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.032528951368798055
          powers: {elevator: 1}
        - coefficient: 0.9957854203822649
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.09545325759404358
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.0396374849457979
          powers: {alpha: 1, elevator: 1}
        - coefficient: 6.586702100564005
          powers: {alpha: 2, elevator: 1}
        - coefficient: -279.6027916980224
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 11.988998205854182
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 89.03432456181874
          powers: {alpha: 2, beta: 3, elevator: 1}
      - - coefficient: -0.10551118318039039
          powers: {elevator: 1}
        - coefficient: -1.4466243064813755
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.20021749218722829
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.0480462896641995
          powers: {alpha: 2, elevator: 1}
        - coefficient: -10.299767066441564
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -205.10737401981575
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 0.26154592815031524
          powers: {beta: 1, elevator: 1}
        - coefficient: 2.5497393280813254
          powers: {beta: 5, elevator: 1}
        - coefficient: 3.281920637145409
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -3.9920700641094715
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.6332636568944051
          powers: {alpha: 1, elevator: 1}
        - coefficient: -9.696357870022643
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -328.95149713127654
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.0959693290720458
          powers: {elevator: 1}
        - coefficient: 0.6906453588971327
          powers: {beta: 2, elevator: 1}
        - coefficient: 9.060666630879595
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.24627410609238706
          powers: {beta: 1, elevator: 1}
        - coefficient: -14.030825422821733
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -17.393392917992365
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.5201361666088999
          powers: {beta: 4, elevator: 1}
        - coefficient: 7.777503420964045
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.7011763111665588
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.7877537809281401
          powers: {beta: 5, elevator: 1}
      - - coefficient: 1.3450086234402614
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.09083234880811886
          powers: {elevator: 1}
        - coefficient: -1.2875699155184281
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.19260243716770323
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.2568991053903938
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.9388279895954992
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.8818304972650239
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.33906425696578296
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.3602504500635167
          powers: {alpha: 1, elevator: 1}
        - coefficient: -20.351065176624402
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -1.0973397987955917
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.1321609165531386
          powers: {elevator: 1}
        - coefficient: 1.263564724194159
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.2718491934462888
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 3.145036021613893
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -3.7239509393139123
          powers: {alpha: 2, elevator: 1}
        - coefficient: -14.89450785146975
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.10141778771216768
          powers: {elevator: 1}
        - coefficient: 0.4423040881007174
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.510382336216868
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.1116631219085093
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.4333075059314948
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.1867424261265294
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: -0.11918880759007958
          powers: {elevator: 1}
        - coefficient: 7.568926221874017
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.088877049760171
          powers: {alpha: 1, elevator: 1}
        - coefficient: -5.60032298822049
          powers: {alpha: 2, elevator: 1}
        - coefficient: 102.2657154200815
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.04342256427532398
          powers: {beta: 1, elevator: 1}
        - coefficient: -14.900103693631774
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -160.29259010742572
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.23336495640341004
          powers: {elevator: 1}
        - coefficient: -0.876389928701091
          powers: {alpha: 1, elevator: 1}
        - coefficient: 6.2315477923533225
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -16.10225745543112
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.9605795209732673
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.049354748681796186
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.0292301978705978
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.2675015116299357
          powers: {elevator: 1}
        - coefficient: 0.2732781584092816
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -14.314542420743262
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 1.104601530752676
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.05911752212950719
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.28134861068436623
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.0870668262385115
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.312424190834419
          powers: {elevator: 1}
        - coefficient: -192.89740414990555
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -24.453929963825296
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.866331268278852
          powers: {beta: 2, elevator: 1}
        - coefficient: -92.4023368291867
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2.5033629093643195
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.10540501749842643
          powers: {beta: 1, elevator: 1}
        - coefficient: -55.14610762639376
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -5.219227612117282
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.43353502785773723
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 7.2783196410727715
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -1.0088749393131713
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 2.759167217706264
          powers: {alpha: 1, elevator: 1}
        - coefficient: -38.14000614132546
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.1744340784251083
          powers: {beta: 1, elevator: 1}
        - coefficient: 10.62866019986593
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.13375385472888085
          powers: {elevator: 1}
        - coefficient: 57.29593503430089
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2.608007844982987
          powers: {beta: 2, elevator: 1}
        - coefficient: -143.057999415898
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.8397578213435505
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -8.717253211719074
          powers: {beta: 4, elevator: 1}
        - coefficient: -16.077527347391648
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 7.806773673658269
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -2.7406938780841443
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.5282236131686302
          powers: {elevator: 1}
        - coefficient: 5.94571794695385
          powers: {alpha: 1, elevator: 1}
        - coefficient: -23.202198066585844
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -9.397745968203038
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.3618329834770425
          powers: {beta: 1, elevator: 1}
        - coefficient: 26.553618734850115
          powers: {alpha: 2, elevator: 1}
        - coefficient: -68.27001488105383
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -7.515239698981974
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 0.5005522124322649
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.6262500882106036
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.3284807166070836
          powers: {beta: 5, elevator: 1}
        - coefficient: 5.587415846489305
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2072.0102799990213
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -3560.5670332224613
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -50.71542278776056
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 1.7642994171004265
          powers: {elevator: 1}
        - coefficient: 8.375719252597332
          powers: {alpha: 1, elevator: 1}
        - coefficient: -10.759534453152677
          powers: {beta: 4, elevator: 1}
        - coefficient: -119.11729651334518
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.39300889132228495
          powers: {beta: 1, elevator: 1}
        - coefficient: -19.206209828772025
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -28.81524461111741
          powers: {alpha: 2, elevator: 1}
        - coefficient: -11.065325751438337
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.104119891011268
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.46738399744635734
          powers: {beta: 5, elevator: 1}
        - coefficient: 338.55579080795025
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
      name: CZ_elevator+10
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -3.345635295272614
          powers: {beta: 5, elevator: 1}
        - coefficient: -10.332548609661206
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.07877813871987159
          powers: {elevator: 1}
        - coefficient: -1.3457614614534346
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.290872072198384
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.9982944664583013
          powers: {beta: 4, elevator: 1}
        - coefficient: -17.531079149478934
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.3636833834500988
          powers: {beta: 1, elevator: 1}
        - coefficient: 2.095464576867571
          powers: {beta: 3, elevator: 1}
      - - coefficient: -1.5453932034937374
          powers: {beta: 5, elevator: 1}
        - coefficient: -1.4471414929261983
          powers: {alpha: 1, elevator: 1}
        - coefficient: 21.816832108610907
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.02063640355117597
          powers: {elevator: 1}
        - coefficient: 2.8604063525800076
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3284.8894389010397
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -0.10700186288500686
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.5769975732958003
          powers: {beta: 3, elevator: 1}
        - coefficient: 3358.9964159925976
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -12.185431106645657
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.1984408389998853
          powers: {alpha: 3, elevator: 1}
        - coefficient: -907.5808216955581
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -49.56233581804539
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.055222721887000024
          powers: {beta: 2, elevator: 1}
        - coefficient: -18.243920785109275
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 633.7522586037936
          powers: {alpha: 3, beta: 1, elevator: 1}
      - - coefficient: -0.04026577879199582
          powers: {elevator: 1}
        - coefficient: -0.13498326722976242
          powers: {beta: 1, elevator: 1}
        - coefficient: -6.6229431150932045
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.10061637579892273
          powers: {beta: 2, elevator: 1}
        - coefficient: 9.997929235072851
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -1.9300711456297566
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -295.9539787133425
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -113.83622412899643
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.7073124693584137
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.04481543945699766
          powers: {elevator: 1}
        - coefficient: -0.7303204357702041
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.21661919865376886
          powers: {beta: 1, elevator: 1}
        - coefficient: 2.5361292911851887
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 14.604611098244924
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.32760867482718103
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.9048181227961611
          powers: {alpha: 1, elevator: 1}
        - coefficient: 31.815715808028138
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.7703775784269503
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.0476209698976118
          powers: {elevator: 1}
        - coefficient: 79.44025894128222
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.3023049312677736
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.891843487603735
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.7048456759940511
          powers: {alpha: 2, elevator: 1}
        - coefficient: -661.6388849089275
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.4127416398192552
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -2.29061032011352
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -2.3948504509595927
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.36704229292736473
          powers: {beta: 1, elevator: 1}
        - coefficient: 2.0891287623250276
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.22908803945132944
          powers: {beta: 4, elevator: 1}
        - coefficient: 26.881639185176752
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -58.737330350758334
          powers: {alpha: 2, beta: 5, elevator: 1}
      - - coefficient: 2.233335121359132
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.048161614271719326
          powers: {elevator: 1}
        - coefficient: 31.582411528223158
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -10.872978610242757
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -123.45896292656056
          powers: {alpha: 3, elevator: 1}
        - coefficient: 673.5451046774039
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.43728655297414926
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.833367230570493
          powers: {beta: 4, elevator: 1}
        - coefficient: -1908.2884776859503
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -8.020422872985478
          powers: {alpha: 2, elevator: 1}
        - coefficient: 137.81034209509664
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -197.84258096718972
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: 0.1992267811978106
          powers: {elevator: 1}
        - coefficient: 4.739020517462934
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.5565377267672192
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.4498831173203062
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.99167939527768
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -137.46742003347842
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 3.054309465453287
          powers: {beta: 4, elevator: 1}
        - coefficient: 254.4819785860642
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 21.50198701935598
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.42630562375002584
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.11339146691299545
          powers: {elevator: 1}
        - coefficient: 1.9537620737961565
          powers: {beta: 4, elevator: 1}
        - coefficient: 4.850858950322525
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.80032375219206
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.06495144674628005
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.04952004601294542
          powers: {elevator: 1}
        - coefficient: 1.8100814242022933
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.7353995774860007
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.033384762732856156
          powers: {beta: 1, elevator: 1}
        - coefficient: 9.387268163876962
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 6.132388452473877
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.04831801240213191
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.10023178150156369
          powers: {elevator: 1}
        - coefficient: 1.650493197204584
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.63475712188226
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.0814774951064325
          powers: {beta: 1, elevator: 1}
        - coefficient: -12.802284639979717
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -40.41325601798323
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.1262911449684911
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.09152756288078924
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.054634651620439734
          powers: {elevator: 1}
        - coefficient: 173.1322741249704
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -373.32063201570196
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2.481005191141004
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.0746496414286766
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.02389230435192809
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -1.305629877136415
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.21349645693673386
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 2.39354120824062
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.09977733077290718
          powers: {elevator: 1}
        - coefficient: -3.107333561439812
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.2018510452238827
          powers: {beta: 1, elevator: 1}
        - coefficient: -1.4074541998066672
          powers: {alpha: 1, elevator: 1}
        - coefficient: 27.04022077555069
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -42.45986801882226
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.04738229025484227
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 101.58671228160742
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -245.27819986389238
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 4.800787919380481
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.31972943538237836
          powers: {elevator: 1}
        - coefficient: -6.099777880635763
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.27130203111945544
          powers: {beta: 1, elevator: 1}
        - coefficient: -128.57897248754009
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -1.2437741004110012
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1144.7050051389588
          powers: {alpha: 3, beta: 4, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - []
      - - coefficient: 0.16200683385729472
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.07391639087296656
          powers: {beta: 1, aileron: 1}
      - - coefficient: 0.016183924864276375
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.0178431524272524
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.12022541322983651
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -0.28940717466366267
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.03059320723290411
          powers: {beta: 1, aileron: 1}
      - - coefficient: 0.04313316684652579
          powers: {beta: 1, aileron: 1}
      - - coefficient: 0.07173992491803541
          powers: {beta: 1, aileron: 1}
        - coefficient: -17.222283521246222
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -1.9055176071812632
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 4.922465642473047
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.6913136897566592
          powers: {beta: 1, aileron: 1}
        - coefficient: -4.1877835176764
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.0514296106315508
          powers: {beta: 3, aileron: 1}
      - - coefficient: -1.7220158214015704
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.279672167495863
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.632086742603634
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -5.379198940002759
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.2871893108090846
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 9.83591908485724
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3.0976146779490574
          powers: {beta: 1, aileron: 1}
        - coefficient: 11.525267029929786
          powers: {beta: 3, aileron: 1}
        - coefficient: -11.813557404066282
          powers: {beta: 5, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.2378346988679163
          powers: {aileron: 1}
        - coefficient: 1.555005529061852
          powers: {beta: 2, aileron: 1}
        - coefficient: -7.594621855516293
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.6301548745733548
          powers: {beta: 4, aileron: 1}
        - coefficient: -98.13740604854388
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.6597613812306595
          powers: {alpha: 1, aileron: 1}
        - coefficient: 105.34510602411669
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.17320706345227846
          powers: {aileron: 1}
        - coefficient: -10.700520341824884
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.26682438114849155
          powers: {beta: 2, aileron: 1}
        - coefficient: 14.838797959811572
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1241.8119749268224
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -3.1451001977052147
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.18001191065763208
          powers: {aileron: 1}
        - coefficient: -9.843982290375397
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1.1305047734896234
          powers: {beta: 2, aileron: 1}
        - coefficient: 267.31576723479776
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 845.9826095466229
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.7226288169303448
          powers: {alpha: 1, aileron: 1}
        - coefficient: 92.82660866148358
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.3039085683643237
          powers: {beta: 4, aileron: 1}
        - coefficient: -368.6154142361843
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.1457588879025271
          powers: {aileron: 1}
        - coefficient: 23.753955809414443
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1824.1483863601093
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.18836980522182792
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.3262137780317779
          powers: {beta: 2, aileron: 1}
        - coefficient: 35.35437271596087
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -156.3040979835811
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -24.584645361923524
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.08937439164934978
          powers: {aileron: 1}
        - coefficient: -59.327370579887265
          powers: {alpha: 3, aileron: 1}
        - coefficient: 22.862671026407973
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.7710671348609873
          powers: {beta: 2, aileron: 1}
        - coefficient: 608.1962776048745
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -1.0024652007735328
          powers: {beta: 4, aileron: 1}
      - - coefficient: 182.26227361708817
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.0260959820747715
          powers: {aileron: 1}
        - coefficient: -4.271122754596318
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -62.33945344009453
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.27321265687102886
          powers: {beta: 4, aileron: 1}
        - coefficient: 5.049662196749998
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 64.36090095500504
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 4.132168264676566
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.05666404435991382
          powers: {aileron: 1}
        - coefficient: -0.31757085163901966
          powers: {beta: 4, aileron: 1}
        - coefficient: -243.69353038188592
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.1293533214819087
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 60.24094792822512
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 1161.71366193988
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -3.438461810680785
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.19939590208837124
          powers: {aileron: 1}
        - coefficient: 302.2509099346451
          powers: {alpha: 3, aileron: 1}
        - coefficient: 10.816726407737535
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 15.311759728862462
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1219.123154968724
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -1.5695408934775505
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.18871225479714848
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.3181403506375349
          powers: {aileron: 1}
        - coefficient: -769.7468107862852
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.30091352167767244
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.077451411253233
          powers: {alpha: 1, aileron: 1}
        - coefficient: -11.40082657807759
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -256.43307071902507
          powers: {alpha: 3, aileron: 1}
        - coefficient: -24.79796402149031
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -79.88234185384368
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.3158492471453292
          powers: {aileron: 1}
        - coefficient: 174.89512517912124
          powers: {alpha: 3, aileron: 1}
        - coefficient: 372.0497944360096
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 1.3444098846902013
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.6160271709997516
          powers: {alpha: 1, aileron: 1}
        - coefficient: 28.77611582357133
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 3.4848548709697456
          powers: {alpha: 2, aileron: 1}
        - coefficient: -3.933804869543646
          powers: {beta: 4, aileron: 1}
      - - coefficient: -54.22848764639153
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.08292191655076968
          powers: {aileron: 1}
        - coefficient: 0.5585419357383831
          powers: {alpha: 1, aileron: 1}
        - coefficient: 4.921232710832988
          powers: {beta: 2, aileron: 1}
        - coefficient: -15.536178745442712
          powers: {beta: 4, aileron: 1}
        - coefficient: 2851.2482600554777
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -21.33119476631858
          powers: {beta: 6, aileron: 1}
        - coefficient: -25.297107261697462
          powers: {alpha: 2, aileron: 1}
        - coefficient: 12.55426589348327
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -1.1467279342016565
          powers: {alpha: 1, aileron: 1}
        - coefficient: -15.367386844316707
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: -0.35295575362643816
          powers: {aileron: 1}
        - coefficient: -2.7479717199788607
          powers: {alpha: 1, aileron: 1}
        - coefficient: 6.053558976960994
          powers: {beta: 2, aileron: 1}
        - coefficient: -21.584949122169945
          powers: {beta: 4, aileron: 1}
        - coefficient: 13.971884371005434
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 166.6376012834598
          powers: {alpha: 2, beta: 4, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.2378346988679163
          powers: {aileron: 1}
        - coefficient: -1.555005529061852
          powers: {beta: 2, aileron: 1}
        - coefficient: 7.594621855516293
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.6301548745733548
          powers: {beta: 4, aileron: 1}
        - coefficient: 98.13740604854388
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.6597613812306595
          powers: {alpha: 1, aileron: 1}
        - coefficient: -105.34510602411669
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.17320706345227846
          powers: {aileron: 1}
        - coefficient: 10.700520341824884
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.26682438114849155
          powers: {beta: 2, aileron: 1}
        - coefficient: -14.838797959811572
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1241.8119749268224
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 3.1451001977052147
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.18001191065763208
          powers: {aileron: 1}
        - coefficient: 9.843982290375397
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1.1305047734896234
          powers: {beta: 2, aileron: 1}
        - coefficient: -267.31576723479776
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -845.9826095466229
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.7226288169303448
          powers: {alpha: 1, aileron: 1}
        - coefficient: -92.82660866148358
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.3039085683643237
          powers: {beta: 4, aileron: 1}
        - coefficient: 368.6154142361843
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.1457588879025271
          powers: {aileron: 1}
        - coefficient: -23.753955809414443
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1824.1483863601093
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.18836980522182792
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.3262137780317779
          powers: {beta: 2, aileron: 1}
        - coefficient: -35.35437271596087
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 156.3040979835811
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 24.584645361923524
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.08937439164934978
          powers: {aileron: 1}
        - coefficient: 59.327370579887265
          powers: {alpha: 3, aileron: 1}
        - coefficient: -22.862671026407973
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.7710671348609873
          powers: {beta: 2, aileron: 1}
        - coefficient: -608.1962776048745
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1.0024652007735328
          powers: {beta: 4, aileron: 1}
      - - coefficient: -182.26227361708817
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.0260959820747715
          powers: {aileron: 1}
        - coefficient: 4.271122754596318
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 62.33945344009453
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.27321265687102886
          powers: {beta: 4, aileron: 1}
        - coefficient: -5.049662196749998
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -64.36090095500504
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -4.132168264676566
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.05666404435991382
          powers: {aileron: 1}
        - coefficient: 0.31757085163901966
          powers: {beta: 4, aileron: 1}
        - coefficient: 243.69353038188592
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.1293533214819087
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -60.24094792822512
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -1161.71366193988
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 3.438461810680785
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.19939590208837124
          powers: {aileron: 1}
        - coefficient: -302.2509099346451
          powers: {alpha: 3, aileron: 1}
        - coefficient: -10.816726407737535
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -15.311759728862462
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1219.123154968724
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1.5695408934775505
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.18871225479714848
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.3181403506375349
          powers: {aileron: 1}
        - coefficient: 769.7468107862852
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.30091352167767244
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.077451411253233
          powers: {alpha: 1, aileron: 1}
        - coefficient: 11.40082657807759
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 256.43307071902507
          powers: {alpha: 3, aileron: 1}
        - coefficient: 24.79796402149031
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 79.88234185384368
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.3158492471453292
          powers: {aileron: 1}
        - coefficient: -174.89512517912124
          powers: {alpha: 3, aileron: 1}
        - coefficient: -372.0497944360096
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -1.3444098846902013
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.6160271709997516
          powers: {alpha: 1, aileron: 1}
        - coefficient: -28.77611582357133
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.4848548709697456
          powers: {alpha: 2, aileron: 1}
        - coefficient: 3.933804869543646
          powers: {beta: 4, aileron: 1}
      - - coefficient: 54.22848764639153
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.08292191655076968
          powers: {aileron: 1}
        - coefficient: -0.5585419357383831
          powers: {alpha: 1, aileron: 1}
        - coefficient: -4.921232710832988
          powers: {beta: 2, aileron: 1}
        - coefficient: 15.536178745442712
          powers: {beta: 4, aileron: 1}
        - coefficient: -2851.2482600554777
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 21.33119476631858
          powers: {beta: 6, aileron: 1}
        - coefficient: 25.297107261697462
          powers: {alpha: 2, aileron: 1}
        - coefficient: -12.55426589348327
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 1.1467279342016565
          powers: {alpha: 1, aileron: 1}
        - coefficient: 15.367386844316707
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: 0.35295575362643816
          powers: {aileron: 1}
        - coefficient: 2.7479717199788607
          powers: {alpha: 1, aileron: 1}
        - coefficient: -6.053558976960994
          powers: {beta: 2, aileron: 1}
        - coefficient: 21.584949122169945
          powers: {beta: 4, aileron: 1}
        - coefficient: -13.971884371005434
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -166.6376012834598
          powers: {alpha: 2, beta: 4, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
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
      - - coefficient: -0.058803233897195384
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.11951733613625988
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.10605183577376291
          powers: {beta: 3, aileron: 1}
      - []
      - - coefficient: 1.1234813671011457
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -1.9200721790427004
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.3401506264500629
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.9473482239129145
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.5305223611278141
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.7743978163001045
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.0585523514920718
          powers: {beta: 1, aileron: 1}
        - coefficient: -3.8493676140057937
          powers: {beta: 3, aileron: 1}
        - coefficient: 4.262693671147881
          powers: {beta: 5, aileron: 1}
      - - coefficient: -10.829758727005217
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3.509125442103779
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 2.0556307793088378
          powers: {beta: 1, aileron: 1}
        - coefficient: -9.103725900898159
          powers: {beta: 3, aileron: 1}
        - coefficient: 9.639437373222894
          powers: {beta: 5, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.13371346704272472
          powers: {aileron: 1}
        - coefficient: -0.7560885426565629
          powers: {beta: 2, aileron: 1}
        - coefficient: 12.644718756606801
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -112.25791449166204
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.056842004391011336
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.061668161544371436
          powers: {aileron: 1}
        - coefficient: 1252.1456326335178
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.11040128932938117
          powers: {beta: 2, aileron: 1}
        - coefficient: 80.26829696028219
          powers: {alpha: 3, aileron: 1}
        - coefficient: -3257.1997109833
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 0.052520752238705296
          powers: {aileron: 1}
        - coefficient: -40.80006851237422
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.15413700429757957
          powers: {beta: 2, aileron: 1}
      - - coefficient: -8.91606474823771
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2629.460593405821
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.035608389644911184
          powers: {aileron: 1}
        - coefficient: -0.17730155092512997
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.34980052447429283
          powers: {beta: 2, aileron: 1}
        - coefficient: -6.190861642778197
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 1.3948559576383994
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.9470168769206764
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.0730255558051021
          powers: {aileron: 1}
        - coefficient: -0.2948415227015021
          powers: {beta: 2, aileron: 1}
        - coefficient: -188.85531770420522
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.1607872126517591
          powers: {aileron: 1}
        - coefficient: -0.5521630084088537
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.9967205865208053
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.8748748059086258
          powers: {alpha: 1, aileron: 1}
        - coefficient: 107.55944381638888
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 62.035942123619776
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.08869546060027277
          powers: {aileron: 1}
        - coefficient: 146.75726191196782
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.6759482243492863
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.5984696659703947
          powers: {beta: 2, aileron: 1}
        - coefficient: 76.54916244743306
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.048131927018223074
          powers: {aileron: 1}
        - coefficient: 66.98130348524363
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.680257479316828
          powers: {alpha: 1, aileron: 1}
        - coefficient: 10.701533402110329
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 67.28584316031281
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.03617771901936581
          powers: {aileron: 1}
        - coefficient: 56.81301946227859
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.8490289653170193
          powers: {beta: 4, aileron: 1}
        - coefficient: -24.093929975691566
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1.5295821726869747
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.1635620005633684
          powers: {beta: 2, aileron: 1}
        - coefficient: -121.31582313554497
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.7464338891233645
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 86.79972603192245
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -5.229577880704618
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.13650571599632114
          powers: {aileron: 1}
        - coefficient: 14.846399785866216
          powers: {beta: 4, aileron: 1}
        - coefficient: -7786.720113742259
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -0.3011003950674966
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -74.05118926197025
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.2256951406595311
          powers: {aileron: 1}
        - coefficient: -5.080036897867167
          powers: {beta: 2, aileron: 1}
        - coefficient: 18.389628677969096
          powers: {beta: 4, aileron: 1}
        - coefficient: 9.487153609950424
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -5.218670643418335
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -9.52986877173967
          powers: {beta: 2, aileron: 1}
        - coefficient: 24.145662152349818
          powers: {beta: 4, aileron: 1}
        - coefficient: -22.145328649288615
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.18140525261355586
          powers: {aileron: 1}
        - coefficient: -146.40436084300447
          powers: {alpha: 2, beta: 4, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.13371346704272472
          powers: {aileron: 1}
        - coefficient: 0.7560885426565629
          powers: {beta: 2, aileron: 1}
        - coefficient: -12.644718756606801
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 112.25791449166204
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.056842004391011336
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.061668161544371436
          powers: {aileron: 1}
        - coefficient: -1252.1456326335178
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.11040128932938117
          powers: {beta: 2, aileron: 1}
        - coefficient: -80.26829696028219
          powers: {alpha: 3, aileron: 1}
        - coefficient: 3257.1997109833
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -0.052520752238705296
          powers: {aileron: 1}
        - coefficient: 40.80006851237422
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.15413700429757957
          powers: {beta: 2, aileron: 1}
      - - coefficient: 8.91606474823771
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2629.460593405821
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.035608389644911184
          powers: {aileron: 1}
        - coefficient: 0.17730155092512997
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.34980052447429283
          powers: {beta: 2, aileron: 1}
        - coefficient: 6.190861642778197
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -1.3948559576383994
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.9470168769206764
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.0730255558051021
          powers: {aileron: 1}
        - coefficient: 0.2948415227015021
          powers: {beta: 2, aileron: 1}
        - coefficient: 188.85531770420522
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.1607872126517591
          powers: {aileron: 1}
        - coefficient: 0.5521630084088537
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.9967205865208053
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.8748748059086258
          powers: {alpha: 1, aileron: 1}
        - coefficient: -107.55944381638888
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -62.035942123619776
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.08869546060027277
          powers: {aileron: 1}
        - coefficient: -146.75726191196782
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.6759482243492863
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.5984696659703947
          powers: {beta: 2, aileron: 1}
        - coefficient: -76.54916244743306
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.048131927018223074
          powers: {aileron: 1}
        - coefficient: -66.98130348524363
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.680257479316828
          powers: {alpha: 1, aileron: 1}
        - coefficient: -10.701533402110329
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -67.28584316031281
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.03617771901936581
          powers: {aileron: 1}
        - coefficient: -56.81301946227859
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.8490289653170193
          powers: {beta: 4, aileron: 1}
        - coefficient: 24.093929975691566
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1.5295821726869747
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.1635620005633684
          powers: {beta: 2, aileron: 1}
        - coefficient: 121.31582313554497
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.7464338891233645
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -86.79972603192245
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 5.229577880704618
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.13650571599632114
          powers: {aileron: 1}
        - coefficient: -14.846399785866216
          powers: {beta: 4, aileron: 1}
        - coefficient: 7786.720113742259
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 0.3011003950674966
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 74.05118926197025
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.2256951406595311
          powers: {aileron: 1}
        - coefficient: 5.080036897867167
          powers: {beta: 2, aileron: 1}
        - coefficient: -18.389628677969096
          powers: {beta: 4, aileron: 1}
        - coefficient: -9.487153609950424
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 5.218670643418335
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 9.52986877173967
          powers: {beta: 2, aileron: 1}
        - coefficient: -24.145662152349818
          powers: {beta: 4, aileron: 1}
        - coefficient: 22.145328649288615
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.18140525261355586
          powers: {aileron: 1}
        - coefficient: 146.40436084300447
          powers: {alpha: 2, beta: 4, aileron: 1}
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
      name: CZ_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - - coefficient: -7.252772040072701
          powers: {alpha: 1, beta: 5, rudder: 1}
      - []
      - []
      - []
      - []
      - []
      - []
      - []
      - - coefficient: 71.59413349867684
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -534.5634757667974
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 2.358430429502122
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -14.395971677192945
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 15.817400758543299
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 795.2194752874537
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: 4159.022513205441
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -649.0558901927885
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -5432.7137175713115
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 59.176367362549286
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -8.960415458218623
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -74.71777534932527
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 17.99248758453287
          powers: {beta: 3, rudder: 1}
        - coefficient: -2.7015361847755544
          powers: {beta: 1, rudder: 1}
        - coefficient: -22.95138526778489
          powers: {beta: 5, rudder: 1}
        - coefficient: 149.90740606569062
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -24.38626937545742
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -177.45087882707674
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 75.97992609114027
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: 35.864545173724885
          powers: {beta: 3, rudder: 1}
        - coefficient: -5.961034765851654
          powers: {beta: 1, rudder: 1}
        - coefficient: -40.856799198024284
          powers: {beta: 5, rudder: 1}
        - coefficient: -151.84610440740965
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -26.879431954839553
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 148.9498839430064
          powers: {alpha: 1, beta: 3, rudder: 1}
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
      name: CZ_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -8.155091921156723
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.09689973402357928
          powers: {rudder: 1}
        - coefficient: 28.67424950080889
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.29012481335729373
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.0755165723944455
          powers: {rudder: 1}
        - coefficient: -0.3230663038836045
          powers: {beta: 2, rudder: 1}
      - - coefficient: 9.23587034719434
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.34701151501607685
          powers: {beta: 4, rudder: 1}
      - - coefficient: 0.946947092972841
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.06662274971096376
          powers: {rudder: 1}
        - coefficient: -0.2585092381434096
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.23310467282022146
          powers: {rudder: 1}
        - coefficient: -0.46819680041117856
          powers: {beta: 2, rudder: 1}
        - coefficient: -4.9886194299163815
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.15588583470325737
          powers: {rudder: 1}
        - coefficient: -0.7366265966284512
          powers: {beta: 4, rudder: 1}
      - - coefficient: 0.17086332170575727
          powers: {rudder: 1}
        - coefficient: 0.8069956162205286
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.5503707868582851
          powers: {beta: 4, rudder: 1}
      - - coefficient: 0.28634866983520185
          powers: {rudder: 1}
        - coefficient: -255.8370529284083
          powers: {alpha: 3, rudder: 1}
        - coefficient: -8.19628478248988
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -25.45252247340077
          powers: {alpha: 2, rudder: 1}
        - coefficient: 31.230216116272295
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 25.3568253868918
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -462.6297181134423
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -81.64391683800132
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: 0.30383696380551833
          powers: {rudder: 1}
        - coefficient: 350.04072666879904
          powers: {alpha: 3, rudder: 1}
        - coefficient: -1698.4360290677912
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 39.06454855508858
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -2.0655153727229663
          powers: {beta: 2, rudder: 1}
        - coefficient: 39.16603861459212
          powers: {alpha: 2, rudder: 1}
        - coefficient: -16.494953278678285
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 5.039460715795133
          powers: {beta: 4, rudder: 1}
      - - coefficient: 0.5767066191692483
          powers: {rudder: 1}
        - coefficient: 7.014625764013099
          powers: {alpha: 1, rudder: 1}
        - coefficient: 19.642018538362265
          powers: {alpha: 2, rudder: 1}
        - coefficient: 3.260708185317708
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -2.785082606017342
          powers: {beta: 2, rudder: 1}
        - coefficient: -8.613358534216253
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 7.664019624421261
          powers: {beta: 4, rudder: 1}
      - - coefficient: 1.88677524780537
          powers: {rudder: 1}
        - coefficient: 9.0957007908805
          powers: {alpha: 1, rudder: 1}
        - coefficient: -116.60346316055295
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -14.135165872067661
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 5.134182314101412
          powers: {alpha: 3, rudder: 1}
        - coefficient: -3.71174712059221
          powers: {beta: 2, rudder: 1}
        - coefficient: 7.067129395948252
          powers: {beta: 4, rudder: 1}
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
      name: CZ_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 8.155091921156723
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.09689973402357928
          powers: {rudder: 1}
        - coefficient: -28.67424950080889
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.29012481335729373
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.0755165723944455
          powers: {rudder: 1}
        - coefficient: 0.3230663038836045
          powers: {beta: 2, rudder: 1}
      - - coefficient: -9.23587034719434
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.34701151501607685
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.946947092972841
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.06662274971096376
          powers: {rudder: 1}
        - coefficient: 0.2585092381434096
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.23310467282022146
          powers: {rudder: 1}
        - coefficient: 0.46819680041117856
          powers: {beta: 2, rudder: 1}
        - coefficient: 4.9886194299163815
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.15588583470325737
          powers: {rudder: 1}
        - coefficient: 0.7366265966284512
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.17086332170575727
          powers: {rudder: 1}
        - coefficient: -0.8069956162205286
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.5503707868582851
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.28634866983520185
          powers: {rudder: 1}
        - coefficient: 255.8370529284083
          powers: {alpha: 3, rudder: 1}
        - coefficient: 8.19628478248988
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 25.45252247340077
          powers: {alpha: 2, rudder: 1}
        - coefficient: -31.230216116272295
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -25.3568253868918
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 462.6297181134423
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 81.64391683800132
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: -0.30383696380551833
          powers: {rudder: 1}
        - coefficient: -350.04072666879904
          powers: {alpha: 3, rudder: 1}
        - coefficient: 1698.4360290677912
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: -39.06454855508858
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 2.0655153727229663
          powers: {beta: 2, rudder: 1}
        - coefficient: -39.16603861459212
          powers: {alpha: 2, rudder: 1}
        - coefficient: 16.494953278678285
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -5.039460715795133
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.5767066191692483
          powers: {rudder: 1}
        - coefficient: -7.014625764013099
          powers: {alpha: 1, rudder: 1}
        - coefficient: -19.642018538362265
          powers: {alpha: 2, rudder: 1}
        - coefficient: -3.260708185317708
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 2.785082606017342
          powers: {beta: 2, rudder: 1}
        - coefficient: 8.613358534216253
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -7.664019624421261
          powers: {beta: 4, rudder: 1}
      - - coefficient: -1.88677524780537
          powers: {rudder: 1}
        - coefficient: -9.0957007908805
          powers: {alpha: 1, rudder: 1}
        - coefficient: 116.60346316055295
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 14.135165872067661
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -5.134182314101412
          powers: {alpha: 3, rudder: 1}
        - coefficient: 3.71174712059221
          powers: {beta: 2, rudder: 1}
        - coefficient: -7.067129395948252
          powers: {beta: 4, rudder: 1}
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
      name: CZ_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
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
      - []
      - - coefficient: 11.787036293960021
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 1.3811557124441582
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -7.5938534414094825
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 33.01779648003173
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 4.3769730762595795
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.5137392491222762
          powers: {beta: 1, rudder: 1}
        - coefficient: -2.585607069041307
          powers: {beta: 3, rudder: 1}
        - coefficient: 2.86015206282049
          powers: {beta: 5, rudder: 1}
        - coefficient: -40.472233511585124
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -26.75530094238489
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 5.467652546442145
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.0845210986181684
          powers: {beta: 1, rudder: 1}
        - coefficient: -5.23793035883847
          powers: {beta: 3, rudder: 1}
        - coefficient: 26.959308181580244
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 5.693634590724532
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -27.133801635755248
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 7.481431791499016
          powers: {beta: 5, rudder: 1}
        - coefficient: 2.0650342417304492
          powers: {beta: 1, rudder: 1}
        - coefficient: -8.53270589470273
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.3351101899583724
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 5.481841133742071
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -13.236189030698815
          powers: {alpha: 1, beta: 3, rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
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
      - - coefficient: 1.942582995702597
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.019534760181748826
          powers: {rudder: 1}
      - - coefficient: -0.013707984120048743
          powers: {rudder: 1}
      - - coefficient: -0.022888954855806956
          powers: {rudder: 1}
      - - coefficient: -0.03782886718006899
          powers: {rudder: 1}
        - coefficient: 1.33976477666947
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 4.910127444024985
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -6.625511220950405
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.5189656050275494
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.02280419718731875
          powers: {rudder: 1}
        - coefficient: -0.8488959178661126
          powers: {beta: 4, rudder: 1}
        - coefficient: -2.9937970192407524
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 3.0941511033487457
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.12794951327008633
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -2.138091479412517
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.8749740399870832
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.033717684891672296
          powers: {rudder: 1}
        - coefficient: -2.9140772304489144
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -29.93771954870465
          powers: {alpha: 2, beta: 6, rudder: 1}
      - - coefficient: -2.317753524753681
          powers: {beta: 4, rudder: 1}
        - coefficient: 1.1502094908589224
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.059483258516143264
          powers: {rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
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
      - - coefficient: -1.942582995702597
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.019534760181748826
          powers: {rudder: 1}
      - - coefficient: 0.013707984120048743
          powers: {rudder: 1}
      - - coefficient: 0.022888954855806956
          powers: {rudder: 1}
      - - coefficient: 0.03782886718006899
          powers: {rudder: 1}
        - coefficient: -1.33976477666947
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -4.910127444024985
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 6.625511220950405
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.5189656050275494
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.02280419718731875
          powers: {rudder: 1}
        - coefficient: 0.8488959178661126
          powers: {beta: 4, rudder: 1}
        - coefficient: 2.9937970192407524
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -3.0941511033487457
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.12794951327008633
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 2.138091479412517
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.8749740399870832
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.033717684891672296
          powers: {rudder: 1}
        - coefficient: 2.9140772304489144
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 29.93771954870465
          powers: {alpha: 2, beta: 6, rudder: 1}
      - - coefficient: 2.317753524753681
          powers: {beta: 4, rudder: 1}
        - coefficient: -1.1502094908589224
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.059483258516143264
          powers: {rudder: 1}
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
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988, 0.6981317007977318, 0.9599310885968813, 1.2217304763960306, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -24.342251760731987
          powers: {q_hat: 1}
        - coefficient: 24046429.806292556
          powers: {q_hat: 4}
        - coefficient: -744.8090297388309
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: -23.600486705776635
          powers: {q_hat: 1}
        - coefficient: 53032575.543732345
          powers: {q_hat: 4}
        - coefficient: -46.818346366808235
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -409.86569589813155
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -442632322634.9447
          powers: {q_hat: 6}
        - coefficient: -3544.386357853939
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -33.33800027837215
          powers: {q_hat: 1}
        - coefficient: 829.5991887003069
          powers: {q_hat: 2}
        - coefficient: -235.26593306793714
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -9305.369597047313
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -289533108.6898416
          powers: {alpha: 1, q_hat: 4}
        - coefficient: 8761115.02620659
          powers: {q_hat: 4}
      - - coefficient: -41.63365538862962
          powers: {q_hat: 1}
        - coefficient: -227.87398650677775
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 796.0906307773656
          powers: {q_hat: 2}
        - coefficient: -261327489.41691384
          powers: {alpha: 1, q_hat: 4}
      - - coefficient: -48.04156830413289
          powers: {q_hat: 1}
        - coefficient: -109.35744672869372
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 432.32588768918913
          powers: {q_hat: 2}
        - coefficient: -11729.901344662621
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 6110.860033963585
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -49.25039894031602
          powers: {q_hat: 1}
        - coefficient: -6271.1920588492785
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 405544.08139893075
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: -49.16852190920821
          powers: {q_hat: 1}
      - - coefficient: -47.0325168303944
          powers: {q_hat: 1}
        - coefficient: 66.26841320655504
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -42.58807621718618
          powers: {q_hat: 1}
        - coefficient: 89.24905653391971
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -35.1291535272569
          powers: {q_hat: 1}
        - coefficient: 87.70965862040957
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 17201.256846844073
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 120736.45824330406
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 672.7056564330218
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 5221.149841431363
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: -31.399404935701046
          powers: {q_hat: 1}
        - coefficient: 1555.1394250966991
          powers: {q_hat: 2}
        - coefficient: 14316.618398226781
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -108743.27548311967
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -1126.399882277723
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 8643.982660808677
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -37.514237030080736
          powers: {q_hat: 1}
        - coefficient: 1632.1806853895832
          powers: {q_hat: 2}
        - coefficient: -19.776346995446023
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 19391.074318722738
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 72.26132789353579
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -3425.158056664886
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: -39.86431030169107
          powers: {q_hat: 1}
        - coefficient: 1132.2198479666943
          powers: {q_hat: 2}
        - coefficient: 1415.1961742208834
          powers: {alpha: 3, q_hat: 2}
        - coefficient: 3.6032904615299852
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -39.836513700236175
          powers: {q_hat: 1}
        - coefficient: 1146.7289131304958
          powers: {q_hat: 2}
      - - coefficient: -39.83886178856301
          powers: {q_hat: 1}
        - coefficient: 1145.336418818754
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
      - - coefficient: -0.10228983263785621
          powers: {beta: 1}
        - coefficient: 0.15393647611050337
          powers: {beta: 3}
        - coefficient: -0.25271644780999125
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.04919415227741753
          powers: {alpha: 2, beta: 1}
      - - coefficient: -0.143380453459979
          powers: {beta: 1}
        - coefficient: 0.16955359704979645
          powers: {beta: 3}
        - coefficient: -0.08609609887843488
          powers: {alpha: 1, beta: 3}
        - coefficient: 2.6935503282817517
          powers: {alpha: 2, beta: 1}
        - coefficient: 20.89090388515492
          powers: {alpha: 2, beta: 5}
        - coefficient: -15.315322311330375
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.1703363971954998
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.15580485218908866
          powers: {alpha: 1, beta: 5}
        - coefficient: 29.55975620284654
          powers: {alpha: 3, beta: 1}
        - coefficient: 226.61336754516702
          powers: {alpha: 3, beta: 5}
        - coefficient: -172.30786503460317
          powers: {alpha: 3, beta: 3}
        - coefficient: -0.012981685739805444
          powers: {beta: 5}
        - coefficient: -3.9142724652707536e-15
          powers: {alpha: 1, beta: 4}
        - coefficient: 8.09287409723445e-15
          powers: {alpha: 1, beta: 6}
      - - coefficient: -0.14604286601740266
          powers: {beta: 1}
        - coefficient: 0.31677281821090814
          powers: {beta: 3}
        - coefficient: 0.8168325790248968
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.024489228125875825
          powers: {alpha: 1, beta: 3}
        - coefficient: 9.236958512969576
          powers: {alpha: 2, beta: 1}
        - coefficient: 25.174755068416278
          powers: {alpha: 2, beta: 5}
        - coefficient: -0.3513297996914659
          powers: {beta: 5}
        - coefficient: -30.91237035577791
          powers: {alpha: 2, beta: 3}
        - coefficient: -10.536636235062712
          powers: {alpha: 3, beta: 1}
        - coefficient: -192.3479990644443
          powers: {alpha: 3, beta: 3}
        - coefficient: -3.366229435802735
          powers: {alpha: 1, beta: 5}
        - coefficient: 431.23087382339236
          powers: {alpha: 3, beta: 5}
        - coefficient: -2.0477427452851053e-14
          powers: {alpha: 2, beta: 4}
        - coefficient: 1.2393494432278478e-17
          powers: {beta: 2}
      - - coefficient: -0.00415886984889498
          powers: {beta: 3}
        - coefficient: -0.03186312116152788
          powers: {beta: 1}
        - coefficient: -3.9805719015959933
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.32571941565767026
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.8589162067668782
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.7182234497240517
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.4502289132948131
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.18379022747724474
          powers: {beta: 5}
        - coefficient: 16.82321569526962
          powers: {alpha: 2, beta: 5}
        - coefficient: 163.70988726697814
          powers: {alpha: 3, beta: 5}
        - coefficient: 19.950985708182685
          powers: {alpha: 3, beta: 1}
        - coefficient: -148.7161654246713
          powers: {alpha: 3, beta: 3}
        - coefficient: -3.414866109271329e-17
          powers: {beta: 4}
        - coefficient: 7.339921071600418e-17
          powers: {beta: 6}
      - - coefficient: -0.27945033992621504
          powers: {beta: 3}
        - coefficient: 0.2647423008997415
          powers: {alpha: 1, beta: 1}
        - coefficient: -1.3779064394681242
          powers: {alpha: 2, beta: 1}
        - coefficient: -10.419861653577032
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.1322490680994076
          powers: {beta: 5}
        - coefficient: -44.93545684945029
          powers: {alpha: 3, beta: 1}
        - coefficient: -3.504617401937457
          powers: {alpha: 1, beta: 3}
        - coefficient: 4.948161896194867
          powers: {alpha: 1, beta: 5}
        - coefficient: 7.526223784551905
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.008890281517510258
          powers: {beta: 1}
        - coefficient: 244.24433230371542
          powers: {alpha: 3, beta: 3}
        - coefficient: -280.01629679743127
          powers: {alpha: 3, beta: 5}
        - coefficient: -9.889886168730287e-18
          powers: {beta: 2}
        - coefficient: 2.361090160874268e-17
          powers: {beta: 6}
      - - coefficient: -0.0465462975159562
          powers: {beta: 1}
        - coefficient: -0.7442178388653002
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.32139878307253017
          powers: {beta: 3}
        - coefficient: 1.720237188673184
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.3025935440533834
          powers: {beta: 5}
        - coefficient: -0.46571468271835526
          powers: {alpha: 2, beta: 1}
        - coefficient: 18.24991449781304
          powers: {alpha: 3, beta: 1}
        - coefficient: -15.047731633468706
          powers: {alpha: 3, beta: 5}
        - coefficient: 5.8860805428896885
          powers: {alpha: 2, beta: 3}
        - coefficient: -7.996854592076849
          powers: {alpha: 2, beta: 5}
        - coefficient: -18.652936739921756
          powers: {alpha: 3, beta: 3}
        - coefficient: -1.133921476482496
          powers: {alpha: 1, beta: 5}
        - coefficient: 4.572133394948009e-16
          powers: {beta: 4}
        - coefficient: -8.839558421124159e-16
          powers: {beta: 6}
      - - coefficient: -0.13244958653916006
          powers: {beta: 1}
        - coefficient: -0.3306551913701827
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.06967989539729902
          powers: {beta: 3}
        - coefficient: 1.4484124918165842
          powers: {alpha: 1, beta: 3}
        - coefficient: 1.1147587004931094
          powers: {alpha: 2, beta: 1}
        - coefficient: -6.120863298030149
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.08014112236024407
          powers: {beta: 5}
        - coefficient: -1.6672589030718765
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.4899864697638583
          powers: {alpha: 3, beta: 1}
        - coefficient: 7.008524460788653
          powers: {alpha: 2, beta: 5}
      - - coefficient: -0.15989230958577091
          powers: {beta: 1}
        - coefficient: -0.06516196002233923
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.1384568444564035
          powers: {alpha: 2, beta: 1}
        - coefficient: -0.38018044558425773
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.036933227871226076
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.456624997786922
          powers: {alpha: 2, beta: 5}
        - coefficient: -0.044318268381281715
          powers: {alpha: 1, beta: 5}
      - - coefficient: -0.17128657522790386
          powers: {beta: 1}
        - coefficient: -0.03767098751230349
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.026300365970929333
          powers: {alpha: 2, beta: 1}
      - - coefficient: -0.17622607896725873
          powers: {beta: 1}
        - coefficient: 0.09902184903436086
          powers: {alpha: 2, beta: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.02833088465824371
          powers: {aileron: 1}
        - coefficient: 0.46788924964387574
          powers: {alpha: 2, aileron: 1}
        - coefficient: -25.054685875412364
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.1322188697679051
          powers: {beta: 2, aileron: 1}
        - coefficient: 142.1531712074812
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1.5406367825835932
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.18131647339459067
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.9949831058441622
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 8.653708994549369
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.03702262711849506
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.1405425265692641
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 15.626536505110558
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: 0.23643305474658644
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.012797156622772891
          powers: {aileron: 1}
        - coefficient: 3.1583896306018917
          powers: {alpha: 3, aileron: 1}
        - coefficient: -2.132561396557814
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.059275188679815675
          powers: {beta: 2, aileron: 1}
        - coefficient: -25.210200217446697
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.054799738599803284
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.1533009490063626
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.0853172957927613
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -161.93379202755744
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -56.60097150570437
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -3.4474815198620155
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.046248912926012305
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.006352751945670931
          powers: {aileron: 1}
        - coefficient: 1.3831174909193797
          powers: {alpha: 2, aileron: 1}
        - coefficient: 14.365764453244314
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.1741218705726726
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 629.917669902762
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.0256971160428565
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.8245351134642545
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1124.7084673658394
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.08605115476128106
          powers: {beta: 4, aileron: 1}
      - - coefficient: -2.787042299261662
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.9732206028912816
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 11.913615404099682
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1229.2106042992373
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 0.039235496980374325
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.06871387378786983
          powers: {beta: 4, aileron: 1}
        - coefficient: 413.40091743927877
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.42401399928028466
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -16.541466583614095
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.00045947120721402733
          powers: {aileron: 1}
        - coefficient: 28.815373392229837
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: -0.0614941038814386
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.004071223007219805
          powers: {aileron: 1}
        - coefficient: -19.879201390286298
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 12.378893055803058
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 1.4261509146379625
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.021558386189089618
          powers: {alpha: 1, aileron: 1}
        - coefficient: 23.274061977275537
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -23.050838872972957
          powers: {alpha: 3, aileron: 1}
        - coefficient: 22.259693039342622
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.44871404916194696
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.5284698777625657
          powers: {beta: 6, aileron: 1}
      - - coefficient: 0.04623644995634469
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.002949258716280198
          powers: {aileron: 1}
        - coefficient: -0.2170346093840675
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.25053644722739743
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.2295220627019005
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.09994342135971132
          powers: {beta: 4, aileron: 1}
        - coefficient: 5.971251244750406
          powers: {alpha: 3, aileron: 1}
        - coefficient: 3.6492150387454263
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -14.590555773689173
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 14.930362950317967
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: 0.042616790921159685
          powers: {beta: 2, aileron: 1}
        - coefficient: 5.218518215323718
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.04328063795684612
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.0006664500317222098
          powers: {aileron: 1}
        - coefficient: -0.12883092194438056
          powers: {alpha: 1, aileron: 1}
        - coefficient: -97.17979429587602
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1411.7563036777417
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -40.20151309672289
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -682.8682436312221
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 63.84463480108702
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.10147047168499271
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.13555150145972938
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.00392576261831227
          powers: {aileron: 1}
        - coefficient: 84.82618583736601
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.9581298587358393
          powers: {alpha: 2, aileron: 1}
        - coefficient: -133.5738210108874
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.14062784681449159
          powers: {alpha: 1, aileron: 1}
        - coefficient: -28.523712132799407
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.3836120758088468
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.3109087010668437
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.0014070182582902038
          powers: {aileron: 1}
        - coefficient: -13.219469788536008
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.24397078653219373
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -348.5636270516383
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -0.007538793545451337
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.010492106171835859
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.958669974612393
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.11737469401021287
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 47.2837910155436
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -39.945705052484534
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.015193991827608043
          powers: {aileron: 1}
        - coefficient: 12.661464494884516
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.5021968156766137
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.10024826175811812
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.075001407236245
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.082979828212003
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.11171386171518996
          powers: {beta: 4, aileron: 1}
        - coefficient: -10.822953107257245
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 229.88000326215447
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -1.0735577393645521
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.5894078693484341
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.20164776893721878
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.0237940220130955
          powers: {aileron: 1}
        - coefficient: 0.03398281741222985
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.12636389564385883
          powers: {beta: 4, aileron: 1}
        - coefficient: 8.178256316171359
          powers: {alpha: 3, aileron: 1}
        - coefficient: -7.183129558600837
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -51.303038874587855
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 0.0566793839008867
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.5671780388201217
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.037491422297550585
          powers: {aileron: 1}
        - coefficient: -0.4161630325233402
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.17937838558618055
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.008266024329011
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.5216749257670006
          powers: {alpha: 2, aileron: 1}
        - coefficient: -4.554003769740401
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -1.8577384092864782
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.23039820507537
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 52.08073282512031
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.07235604868393504
          powers: {aileron: 1}
        - coefficient: -0.6794400612702483
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.6003261541363933
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.23314419044888102
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.126208716179576
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.831480223124694
          powers: {alpha: 2, aileron: 1}
        - coefficient: -18.891423729615937
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 11.146188014004677
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -123.08550909907906
          powers: {alpha: 3, beta: 4, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.45618611359108835
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.6613060786492664
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 60.41010929678599
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.09839087090973733
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.390534265144526
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 5.296482178743229
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.3906901163289235
          powers: {beta: 3, aileron: 1}
        - coefficient: 378.3653116610313
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1.2513092546144304
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -345.75786139291165
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 20.28995901082509
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 3.3847924308987904
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.29039484217667977
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.499068787864141
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.07513236914191147
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.3710375060361506
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -12.948999105320068
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.48603375528334686
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.2821628516134463
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 95.26942991611631
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 15.600599845933012
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.39121620745124686
          powers: {beta: 3, aileron: 1}
        - coefficient: -189.92917264007826
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.3458500001465132
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.39519208392435073
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.0013693061466471847
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.5783813864880785
          powers: {beta: 5, aileron: 1}
        - coefficient: -4.952002563192612
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -90.92999040250128
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 68.60999266456857
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.7362850797519761
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 568.8264828983081
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -0.578335489607742
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.18856964546510888
          powers: {beta: 5, aileron: 1}
        - coefficient: -6.613014035643036
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -4.952999827589301
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 4.619804336956618
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -261.66729254266266
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 424.12977314147264
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 20.763316723401733
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.05516146576037978
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.294570678285247
          powers: {beta: 3, aileron: 1}
        - coefficient: -47.23388516466899
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -0.02143021559817729
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.032784106777064365
          powers: {beta: 1, aileron: 1}
        - coefficient: 62.0640012637145
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 7.662522616481729
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.0426269248323692
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.6651120122335036
          powers: {beta: 3, aileron: 1}
        - coefficient: -97.55078699706614
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -8.021897949967013
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 117.07802591179158
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -12.026000695210001
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -226.94142178095
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -0.001902921077543298
          powers: {beta: 3, aileron: 1}
        - coefficient: -238.17256376783754
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1189.922385266841
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.02795875957755758
          powers: {beta: 5, aileron: 1}
        - coefficient: -8.431038196543604
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -32.39798075199521
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.05083825635228154
          powers: {beta: 1, aileron: 1}
        - coefficient: 78.30796061380774
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1443.3765732938334
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.4361719337160958
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.9809219935413245
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1.9295392476943514
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -5.002742557592971
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.18034182638962537
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.6905997202308213
          powers: {beta: 3, aileron: 1}
        - coefficient: -381.1330494905406
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.6472754798916407
          powers: {beta: 5, aileron: 1}
        - coefficient: 17.95950503599736
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 47.86298151627416
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -19.092119090342997
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -42.64173649188242
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -3.8076731095056053
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 24.61915139119715
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 493.70096194417766
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -0.20957536417977454
          powers: {beta: 1, aileron: 1}
        - coefficient: -19.458212347293152
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.5559287677574336
          powers: {beta: 3, aileron: 1}
        - coefficient: 4.1878942612245185
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 19.49703102626194
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -8.376154490557381
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -529.4866073974473
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2007.6905625954485
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 32.127040020381216
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.5651746500798677
          powers: {beta: 5, aileron: 1}
        - coefficient: -19.590490926042264
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -2078.608254989492
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 478.9130120686247
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.6417692778866952
          powers: {beta: 3, aileron: 1}
        - coefficient: -1426.1095266054654
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -144.59553438949538
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.7851842820993227
          powers: {beta: 5, aileron: 1}
        - coefficient: 162.61430442255093
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1748.5263575650756
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.8957440799613067
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -7.817114833857316
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 9.813962912556494
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 42.309292580755034
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.013686982115272224
          powers: {beta: 1, aileron: 1}
      - - coefficient: 6.195809969727659
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -25.04866554426652
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 254.38178715354428
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -5.024569340035065
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.3245011956956347
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.7847266344145558
          powers: {beta: 3, aileron: 1}
        - coefficient: -349.7408457194433
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1332.7654939009908
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.4864548817008935
          powers: {beta: 5, aileron: 1}
        - coefficient: -678.8376032442994
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -231.78429515739032
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 1.5389768452613162
          powers: {beta: 1, aileron: 1}
        - coefficient: 13.773106864820244
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3.375878298354038
          powers: {beta: 3, aileron: 1}
        - coefficient: -37.12493021393035
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2.8499286422322814
          powers: {beta: 5, aileron: 1}
        - coefficient: -14.77480044068428
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 38.05474362635279
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -118.51065759997756
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1231.588321354875
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 7422.0109072612795
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -9510.972705791784
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 99.57842766341498
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 3.818519617536129
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.33338528012195
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -8.092387920271088
          powers: {beta: 3, aileron: 1}
        - coefficient: -57.173557461733935
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 6.422300116538973
          powers: {beta: 5, aileron: 1}
        - coefficient: -45.49515681457159
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 300.49826644442
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -397.51552302403627
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 31.60012111035326
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -489.5990409697105
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1806.2286281398287
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1834.522286452436
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 4.490596943456654
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.2005087393840714
          powers: {beta: 3, aileron: 1}
        - coefficient: 8.669251413582668
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -40.849642985851524
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 16.265623847233922
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -3.7833134522191987
          powers: {beta: 5, aileron: 1}
        - coefficient: 1242.308489233897
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 212.2381599144101
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -5504.0660891628
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1164.4230540259925
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1015.685974355409
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 6003.515719677948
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
      name: Cl_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.45618611359108835
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.6613060786492664
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -60.41010929678599
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.09839087090973733
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.390534265144526
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -5.296482178743229
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.3906901163289235
          powers: {beta: 3, aileron: 1}
        - coefficient: -378.3653116610313
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1.2513092546144304
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 345.75786139291165
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -20.28995901082509
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -3.3847924308987904
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.29039484217667977
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.499068787864141
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.07513236914191147
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.3710375060361506
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 12.948999105320068
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.48603375528334686
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.2821628516134463
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -95.26942991611631
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -15.600599845933012
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 0.39121620745124686
          powers: {beta: 3, aileron: 1}
        - coefficient: 189.92917264007826
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1.3458500001465132
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.39519208392435073
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.0013693061466471847
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.5783813864880785
          powers: {beta: 5, aileron: 1}
        - coefficient: 4.952002563192612
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 90.92999040250128
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -68.60999266456857
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.7362850797519761
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -568.8264828983081
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 0.578335489607742
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.18856964546510888
          powers: {beta: 5, aileron: 1}
        - coefficient: 6.613014035643036
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4.952999827589301
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -4.619804336956618
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 261.66729254266266
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -424.12977314147264
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -20.763316723401733
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.05516146576037978
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.294570678285247
          powers: {beta: 3, aileron: 1}
        - coefficient: 47.23388516466899
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 0.02143021559817729
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.032784106777064365
          powers: {beta: 1, aileron: 1}
        - coefficient: -62.0640012637145
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -7.662522616481729
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1.0426269248323692
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.6651120122335036
          powers: {beta: 3, aileron: 1}
        - coefficient: 97.55078699706614
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 8.021897949967013
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -117.07802591179158
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 12.026000695210001
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 226.94142178095
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 0.001902921077543298
          powers: {beta: 3, aileron: 1}
        - coefficient: 238.17256376783754
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1189.922385266841
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.02795875957755758
          powers: {beta: 5, aileron: 1}
        - coefficient: 8.431038196543604
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 32.39798075199521
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.05083825635228154
          powers: {beta: 1, aileron: 1}
        - coefficient: -78.30796061380774
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1443.3765732938334
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.4361719337160958
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1.9809219935413245
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1.9295392476943514
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 5.002742557592971
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.18034182638962537
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.6905997202308213
          powers: {beta: 3, aileron: 1}
        - coefficient: 381.1330494905406
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.6472754798916407
          powers: {beta: 5, aileron: 1}
        - coefficient: -17.95950503599736
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -47.86298151627416
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 19.092119090342997
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 42.64173649188242
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 3.8076731095056053
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -24.61915139119715
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -493.70096194417766
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 0.20957536417977454
          powers: {beta: 1, aileron: 1}
        - coefficient: 19.458212347293152
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.5559287677574336
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.1878942612245185
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -19.49703102626194
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 8.376154490557381
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 529.4866073974473
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2007.6905625954485
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -32.127040020381216
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.5651746500798677
          powers: {beta: 5, aileron: 1}
        - coefficient: 19.590490926042264
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2078.608254989492
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -478.9130120686247
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.6417692778866952
          powers: {beta: 3, aileron: 1}
        - coefficient: 1426.1095266054654
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 144.59553438949538
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.7851842820993227
          powers: {beta: 5, aileron: 1}
        - coefficient: -162.61430442255093
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1748.5263575650756
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.8957440799613067
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 7.817114833857316
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -9.813962912556494
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -42.309292580755034
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.013686982115272224
          powers: {beta: 1, aileron: 1}
      - - coefficient: -6.195809969727659
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 25.04866554426652
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -254.38178715354428
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 5.024569340035065
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.3245011956956347
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.7847266344145558
          powers: {beta: 3, aileron: 1}
        - coefficient: 349.7408457194433
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1332.7654939009908
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.4864548817008935
          powers: {beta: 5, aileron: 1}
        - coefficient: 678.8376032442994
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 231.78429515739032
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -1.5389768452613162
          powers: {beta: 1, aileron: 1}
        - coefficient: -13.773106864820244
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 3.375878298354038
          powers: {beta: 3, aileron: 1}
        - coefficient: 37.12493021393035
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2.8499286422322814
          powers: {beta: 5, aileron: 1}
        - coefficient: 14.77480044068428
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -38.05474362635279
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 118.51065759997756
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1231.588321354875
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -7422.0109072612795
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 9510.972705791784
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -99.57842766341498
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -3.818519617536129
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.33338528012195
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 8.092387920271088
          powers: {beta: 3, aileron: 1}
        - coefficient: 57.173557461733935
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -6.422300116538973
          powers: {beta: 5, aileron: 1}
        - coefficient: 45.49515681457159
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -300.49826644442
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 397.51552302403627
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -31.60012111035326
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 489.5990409697105
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1806.2286281398287
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1834.522286452436
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -4.490596943456654
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.2005087393840714
          powers: {beta: 3, aileron: 1}
        - coefficient: -8.669251413582668
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 40.849642985851524
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -16.265623847233922
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3.7833134522191987
          powers: {beta: 5, aileron: 1}
        - coefficient: -1242.308489233897
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -212.2381599144101
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 5504.0660891628
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -1164.4230540259925
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1015.685974355409
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -6003.515719677948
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
      name: Cl_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.04080911797129603
          powers: {aileron: 1}
        - coefficient: -0.3830525530781596
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.09892240258452549
          powers: {beta: 2, aileron: 1}
        - coefficient: 10.28496785950826
          powers: {alpha: 2, aileron: 1}
        - coefficient: -14.923859231811438
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.12004289909553532
          powers: {beta: 4, aileron: 1}
        - coefficient: 18.66824676096043
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.9805751344203567
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -50.72396727158126
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.15786394809537266
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.06356701151460745
          powers: {aileron: 1}
        - coefficient: -3.01388586428773
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.014976293922076812
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.12780874496301725
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.1315520606904461
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 12.942906002319841
          powers: {alpha: 3, aileron: 1}
        - coefficient: 17.193933872500224
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 1.0498604442109614
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.599821377817645
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.009650117431044403
          powers: {beta: 4, aileron: 1}
        - coefficient: 110.74174041031247
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -74.4314320158522
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -0.05734419136243559
          powers: {aileron: 1}
        - coefficient: 0.32876491205556135
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.04383629983219175
          powers: {beta: 2, aileron: 1}
        - coefficient: -51.04183965246274
          powers: {alpha: 3, aileron: 1}
        - coefficient: -6.886913843470093
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.969481230082232
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.0008771456330427463
          powers: {beta: 4, aileron: 1}
        - coefficient: -61.60488488096543
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -3.777010679231224
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 1.2218933037566657
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 619.5604902499925
          powers: {alpha: 3, beta: 6, aileron: 1}
      - - coefficient: -0.04104620281995986
          powers: {aileron: 1}
        - coefficient: 0.04187746469698582
          powers: {beta: 2, aileron: 1}
        - coefficient: 3706.768584149624
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.08188471997091729
          powers: {alpha: 2, aileron: 1}
        - coefficient: -6.2040229343486955
          powers: {alpha: 3, aileron: 1}
        - coefficient: -4929.569197358432
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -0.03431202750648758
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.04772546957715793
          powers: {alpha: 1, aileron: 1}
        - coefficient: -25.114675269073604
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 131.597768574819
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -165.4068696743647
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -496.8223719223724
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -0.048993716770291074
          powers: {aileron: 1}
        - coefficient: 0.2107000617617376
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.32915411824280766
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.578723269235447
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.4907285024470533
          powers: {beta: 6, aileron: 1}
        - coefficient: 49.90431008637186
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -262.1098108944535
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 2.1300396666838552
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.10594452790350538
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3.241060465037903
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 7.418979800955052
          powers: {alpha: 3, aileron: 1}
        - coefficient: -57.336150002786724
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 29.75398295379673
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 312.15744588109055
          powers: {alpha: 2, beta: 6, aileron: 1}
      - - coefficient: -0.04028704981644571
          powers: {aileron: 1}
        - coefficient: 0.06344823946073673
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.1929993762750025
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.12577941211020172
          powers: {beta: 4, aileron: 1}
        - coefficient: -1.5552312825725292
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 4.544908882428134
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.13627621114351943
          powers: {beta: 6, aileron: 1}
        - coefficient: -3.8517163293123398
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 0.27494803802960704
          powers: {alpha: 2, aileron: 1}
        - coefficient: 5.025818583023577
          powers: {alpha: 3, aileron: 1}
        - coefficient: -21.205597079944603
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -0.029938948847149666
          powers: {aileron: 1}
        - coefficient: 0.24930922834765415
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.0562983911992315
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.495612303461395
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -5.660758178709535
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 3.9480113825725276
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 24.430284878380817
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.08322920039416193
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.35055835293970694
          powers: {alpha: 2, aileron: 1}
        - coefficient: 96.08387575270918
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -140.99037618393203
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -9.124720470410605
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.02004068833986554
          powers: {aileron: 1}
        - coefficient: 0.10114224558110153
          powers: {beta: 4, aileron: 1}
        - coefficient: 9.957978271031374
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.9881187889363178
          powers: {alpha: 2, aileron: 1}
        - coefficient: 2.837299827800202
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.4042313559998456
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.04517797190112696
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.04040965109400382
          powers: {beta: 2, aileron: 1}
        - coefficient: -6.872090197040832
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -135.0909498725972
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 287.0484529780552
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.24785360837217085
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.021539389470831064
          powers: {aileron: 1}
        - coefficient: 0.014065965912066858
          powers: {beta: 4, aileron: 1}
        - coefficient: -10.203748449472279
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 0.45500174490317447
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.0038972951873715318
          powers: {alpha: 1, aileron: 1}
        - coefficient: 11.068883994815689
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.017078013396390753
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.6311068079950015
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.6875779014154543
          powers: {alpha: 2, aileron: 1}
        - coefficient: 3.195677489444343
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -6.647464470253356
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.02188202798737732
          powers: {aileron: 1}
        - coefficient: 0.02833819217565852
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.2645933549687909
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1.2828466273318235
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.024925716200143146
          powers: {aileron: 1}
        - coefficient: 0.12350920666694275
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.054419913842362
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.008078735691093023
          powers: {alpha: 1, aileron: 1}
        - coefficient: 9.64155542412015
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.7235842801552388
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.0795611231955873
          powers: {beta: 4, aileron: 1}
        - coefficient: -1.5571028294494085
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.9727753026549095
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -19.555630766376044
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.05636515304554382
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.037491296234610026
          powers: {aileron: 1}
        - coefficient: -283.2622177829609
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.27881107746323797
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.16996761736094299
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.2684260103947935
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.8949174086740826
          powers: {alpha: 2, aileron: 1}
        - coefficient: 5.687739225083472
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 109.585682559291
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -3.3242089708598774
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 648.7887703704771
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.07249903360439977
          powers: {aileron: 1}
        - coefficient: 0.46463789579178766
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.575136566090065
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.23565925089783096
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.3155766406849543
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1.133390990085911
          powers: {alpha: 2, aileron: 1}
        - coefficient: 82.12126468758082
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -246.11647317509073
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -33.47223569416924
          powers: {alpha: 2, beta: 2, aileron: 1}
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
      name: Cl_aileron+-20pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.0821935829466052
          powers: {beta: 1, aileron: 1}
        - coefficient: 111.81504919634848
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.03387981240700728
          powers: {beta: 5, aileron: 1}
        - coefficient: -15.963631039733386
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2.681746215689397
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1.2639678553674571
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -52.8992194557793
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.34723629868159367
          powers: {beta: 3, aileron: 1}
        - coefficient: -2.973275159042139
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2.9995778299939704
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 367.6240795507617
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -708.1857618522705
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -23.86912440569138
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -2.789181241905909
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.050726323537748225
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.0722438134771744
          powers: {beta: 1, aileron: 1}
        - coefficient: 44.0041010703286
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2.1865896894609747
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.29925819552593835
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.1600002251779843
          powers: {beta: 3, aileron: 1}
        - coefficient: -62.20820425120359
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.16458369016040902
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 3.4367057957056795
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.2885361752412354
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.03173909744641863
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.5522232161965506
          powers: {beta: 5, aileron: 1}
        - coefficient: -536.7055064659731
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 132.37556250596364
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 4.52618221858483
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 102.93449907515831
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -78.6378012056169
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.23244012320564905
          powers: {beta: 3, aileron: 1}
        - coefficient: -142.5990843705907
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 313.09275143261885
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1257.2643138897497
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.019011531300327216
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.291354803612495
          powers: {beta: 5, aileron: 1}
        - coefficient: -4.964121240373971
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.13515612806625868
          powers: {beta: 3, aileron: 1}
        - coefficient: 1.8474366584108926
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.17726626723501618
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.7949845360001575
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.8777562819441568
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -0.5397011237897545
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 69.16385812248504
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.04794210299927087
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.15805281321161
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.7157366897389034
          powers: {beta: 3, aileron: 1}
        - coefficient: -8.430603431529432
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -10.39691252810986
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.1672589846018398
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.2093762812999569
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.022216227514330503
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.02571817872240427
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.502420699116708
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1.3644900142277976
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.032927888323258346
          powers: {beta: 3, aileron: 1}
        - coefficient: 12.684948868858458
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -24.87086295543792
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 11.457982896320473
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -7.085336119618327
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 4.844887102504736
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 0.3434220950574227
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.24944702784340236
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.4554048836191496
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.029604220313202454
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.8073924590027082
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.8212651162740638
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 39.658854441948435
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -3.6309141663630933
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3.686515470474772
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 22.44400847719004
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 0.4236635403338258
          powers: {beta: 3, aileron: 1}
        - coefficient: -1537.417620375582
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.4212080298545131
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.06292773298721394
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.7148161377099911
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 415.94750520180645
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 15.715644106450696
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -26.177218510870535
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2.482657180039451
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1787.9407894691103
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -214.607088557593
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.394748996991343
          powers: {beta: 5, aileron: 1}
        - coefficient: -38.79126127733085
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.35917900865196495
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.8105252624154238
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1.5524508833312176
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.6566143767330317
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.020748997400211553
          powers: {beta: 1, aileron: 1}
        - coefficient: 86.80602833681021
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -67.94556512075692
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 261.7178545031352
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -2.4278681332116494
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 12.658259177435426
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -61.24915019717322
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.03102521770410361
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.2525469727913163
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.2793169378070889
          powers: {beta: 3, aileron: 1}
        - coefficient: 44.46190365489791
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.5221574818175828
          powers: {beta: 5, aileron: 1}
      - - coefficient: -0.5920535745499774
          powers: {beta: 1, aileron: 1}
        - coefficient: -7.092529724040424
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.9377192482348466
          powers: {beta: 3, aileron: 1}
        - coefficient: 20.932507851874252
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 39.489109849389045
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1046.6447384180797
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -5015.191553456095
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -22.60591101308984
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 5566.39098719615
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.6472314504798801
          powers: {beta: 5, aileron: 1}
        - coefficient: 249.9349951918378
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -199.92090607055763
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -1.424843306472199
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.644422030618526
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.8693691484825007
          powers: {beta: 5, aileron: 1}
        - coefficient: 65.34175524003253
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -366.3772495718188
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 442.4017143710755
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -51.108760439605376
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 65.28449474948876
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1.8943818185933172
          powers: {beta: 3, aileron: 1}
        - coefficient: 486.1921582089896
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2289.3015034223545
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -2076.818520780863
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -0.23901289519892766
          powers: {beta: 1, aileron: 1}
        - coefficient: 57.10520006465277
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 11.474189535921282
          powers: {beta: 5, aileron: 1}
        - coefficient: -7.846243367303769
          powers: {beta: 3, aileron: 1}
        - coefficient: -42.821914583835664
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3.307211703314878
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1205.4571695298737
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1101.732648346489
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1262.2568516454467
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 5334.9083319319725
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -231.1973091175964
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -5927.909785558018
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
      name: Cl_aileron+-20neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.0821935829466052
          powers: {beta: 1, aileron: 1}
        - coefficient: -111.81504919634848
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.03387981240700728
          powers: {beta: 5, aileron: 1}
        - coefficient: 15.963631039733386
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2.681746215689397
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1.2639678553674571
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 52.8992194557793
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.34723629868159367
          powers: {beta: 3, aileron: 1}
        - coefficient: 2.973275159042139
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2.9995778299939704
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -367.6240795507617
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 708.1857618522705
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 23.86912440569138
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 2.789181241905909
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.050726323537748225
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.0722438134771744
          powers: {beta: 1, aileron: 1}
        - coefficient: -44.0041010703286
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2.1865896894609747
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.29925819552593835
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.1600002251779843
          powers: {beta: 3, aileron: 1}
        - coefficient: 62.20820425120359
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.16458369016040902
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -3.4367057957056795
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.2885361752412354
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.03173909744641863
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.5522232161965506
          powers: {beta: 5, aileron: 1}
        - coefficient: 536.7055064659731
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -132.37556250596364
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -4.52618221858483
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -102.93449907515831
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 78.6378012056169
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.23244012320564905
          powers: {beta: 3, aileron: 1}
        - coefficient: 142.5990843705907
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -313.09275143261885
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1257.2643138897497
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.019011531300327216
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.291354803612495
          powers: {beta: 5, aileron: 1}
        - coefficient: 4.964121240373971
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.13515612806625868
          powers: {beta: 3, aileron: 1}
        - coefficient: -1.8474366584108926
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.17726626723501618
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1.7949845360001575
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.8777562819441568
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 0.5397011237897545
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -69.16385812248504
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.04794210299927087
          powers: {beta: 1, aileron: 1}
        - coefficient: -1.15805281321161
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.7157366897389034
          powers: {beta: 3, aileron: 1}
        - coefficient: 8.430603431529432
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 10.39691252810986
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.1672589846018398
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 0.2093762812999569
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.022216227514330503
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.02571817872240427
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.502420699116708
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1.3644900142277976
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.032927888323258346
          powers: {beta: 3, aileron: 1}
        - coefficient: -12.684948868858458
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 24.87086295543792
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -11.457982896320473
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 7.085336119618327
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -4.844887102504736
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -0.3434220950574227
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.24944702784340236
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.4554048836191496
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.029604220313202454
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.8073924590027082
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.8212651162740638
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -39.658854441948435
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 3.6309141663630933
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3.686515470474772
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -22.44400847719004
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -0.4236635403338258
          powers: {beta: 3, aileron: 1}
        - coefficient: 1537.417620375582
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.4212080298545131
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.06292773298721394
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.7148161377099911
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -415.94750520180645
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -15.715644106450696
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 26.177218510870535
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2.482657180039451
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1787.9407894691103
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 214.607088557593
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.394748996991343
          powers: {beta: 5, aileron: 1}
        - coefficient: 38.79126127733085
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.35917900865196495
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.8105252624154238
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.5524508833312176
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.6566143767330317
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.020748997400211553
          powers: {beta: 1, aileron: 1}
        - coefficient: -86.80602833681021
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 67.94556512075692
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -261.7178545031352
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 2.4278681332116494
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -12.658259177435426
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 61.24915019717322
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.03102521770410361
          powers: {beta: 1, aileron: 1}
        - coefficient: -1.2525469727913163
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.2793169378070889
          powers: {beta: 3, aileron: 1}
        - coefficient: -44.46190365489791
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.5221574818175828
          powers: {beta: 5, aileron: 1}
      - - coefficient: 0.5920535745499774
          powers: {beta: 1, aileron: 1}
        - coefficient: 7.092529724040424
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.9377192482348466
          powers: {beta: 3, aileron: 1}
        - coefficient: -20.932507851874252
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -39.489109849389045
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1046.6447384180797
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 5015.191553456095
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 22.60591101308984
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -5566.39098719615
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.6472314504798801
          powers: {beta: 5, aileron: 1}
        - coefficient: -249.9349951918378
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 199.92090607055763
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 1.424843306472199
          powers: {beta: 1, aileron: 1}
        - coefficient: -5.644422030618526
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.8693691484825007
          powers: {beta: 5, aileron: 1}
        - coefficient: -65.34175524003253
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 366.3772495718188
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -442.4017143710755
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 51.108760439605376
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -65.28449474948876
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1.8943818185933172
          powers: {beta: 3, aileron: 1}
        - coefficient: -486.1921582089896
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2289.3015034223545
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 2076.818520780863
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 0.23901289519892766
          powers: {beta: 1, aileron: 1}
        - coefficient: -57.10520006465277
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -11.474189535921282
          powers: {beta: 5, aileron: 1}
        - coefficient: 7.846243367303769
          powers: {beta: 3, aileron: 1}
        - coefficient: 42.821914583835664
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -3.307211703314878
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1205.4571695298737
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1101.732648346489
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1262.2568516454467
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -5334.9083319319725
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 231.1973091175964
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 5927.909785558018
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
      name: Cl_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.013278997609047168
          powers: {rudder: 1}
        - coefficient: -0.050333740685319525
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.010951331296041818
          powers: {rudder: 1}
        - coefficient: -0.042042119059349826
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.013158182490755628
          powers: {rudder: 1}
        - coefficient: -0.02759255111358946
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.012234217010659914
          powers: {rudder: 1}
        - coefficient: -0.026211614457634213
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.00797354508246225
          powers: {rudder: 1}
        - coefficient: 15.477642936936869
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -0.028934593738276154
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.21388124767080804
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.01588055957731561
          powers: {rudder: 1}
        - coefficient: 0.13979097923340209
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.07113291212946761
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.28744154540651207
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.1691884874940795
          powers: {beta: 4, rudder: 1}
      - - coefficient: 0.1437488737535013
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.015140783035546666
          powers: {rudder: 1}
        - coefficient: 0.1815171019222404
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.2545498191814922
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.2848517230626755
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.7757477323871437
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.13632271306280053
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.0017540349977
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -4.627392216377774
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.006983548843398594
          powers: {rudder: 1}
        - coefficient: -1.7565161350259297
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.3048737704371733
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.05858751933238798
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.128585281149075
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 4.61433512933888
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 1161.0207095828018
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.47474344245523636
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.05035979944931604
          powers: {rudder: 1}
        - coefficient: -52.0294259177378
          powers: {alpha: 3, rudder: 1}
        - coefficient: -5.558605783883492
          powers: {alpha: 2, rudder: 1}
        - coefficient: 34.14608690342805
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.455499797581913
          powers: {beta: 4, rudder: 1}
        - coefficient: -2.9342720462927647
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 6.969733703342816
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -1755.0000007371225
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 0.31730153844084363
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 22.667741997280064
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 91.27886483168493
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -1.1612440119843424
          powers: {alpha: 1, rudder: 1}
        - coefficient: -26.62146568905871
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -3.0369041587775856
          powers: {alpha: 2, rudder: 1}
        - coefficient: -140.58254400706625
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 0.0922805492902138
          powers: {beta: 2, rudder: 1}
      - - coefficient: 4.858609856521136
          powers: {beta: 2, rudder: 1}
        - coefficient: 35.26223069559897
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.2846010879925646
          powers: {rudder: 1}
        - coefficient: -2.1792722053218543
          powers: {alpha: 1, rudder: 1}
        - coefficient: -5.967715563219782
          powers: {beta: 4, rudder: 1}
        - coefficient: -45.31849968160639
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 1.0354578014801974
          powers: {alpha: 2, rudder: 1}
        - coefficient: 98.39662390722052
          powers: {alpha: 3, beta: 2, rudder: 1}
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
      name: Cl_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.13107156496456787
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.12419467025961528
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.18118302782322318
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.5147460508091348
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 1.5532213266139676
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -0.10847004798889866
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.7459086055160907
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 0.03622278429592249
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.5659119908141905
          powers: {alpha: 1, beta: 5, rudder: 1}
      - []
      - - coefficient: -0.2528230854570694
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.12607295428919799
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.05164944798430617
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.07813109948100903
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.12669342375916082
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.0701986048857886
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -0.12748280928266673
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.16417834157624855
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.109623238952993
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -4.491633076707724
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 4.2924195594304155
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -0.4624842700387646
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.0726686874257642
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.5207605656490455
          powers: {beta: 5, rudder: 1}
      - - coefficient: -333.85268027101654
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 56.03910201726324
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 419.90314972266276
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -2.980761986254216
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.48120053058345635
          powers: {beta: 1, rudder: 1}
        - coefficient: 3.639098970953056
          powers: {beta: 5, rudder: 1}
        - coefficient: -43.807487012975116
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 6.4922183486525045
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 56.61754773147984
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -2.651600042450816
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -12.593845376740292
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.9838537281703512
          powers: {beta: 1, rudder: 1}
        - coefficient: 15.325359310513504
          powers: {beta: 5, rudder: 1}
        - coefficient: -64.6730037538444
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 10.483914225469348
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 75.19969546384932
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cl_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.13107156496456787
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.12419467025961528
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.18118302782322318
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.5147460508091348
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -1.5532213266139676
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 0.10847004798889866
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.7459086055160907
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -0.03622278429592249
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.5659119908141905
          powers: {alpha: 1, beta: 5, rudder: 1}
      - []
      - - coefficient: 0.2528230854570694
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.12607295428919799
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.05164944798430617
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.07813109948100903
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.12669342375916082
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.0701986048857886
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 0.12748280928266673
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.16417834157624855
          powers: {beta: 5, rudder: 1}
        - coefficient: -1.109623238952993
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 4.491633076707724
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -4.2924195594304155
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 0.4624842700387646
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.0726686874257642
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.5207605656490455
          powers: {beta: 5, rudder: 1}
      - - coefficient: 333.85268027101654
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -56.03910201726324
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -419.90314972266276
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: 2.980761986254216
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.48120053058345635
          powers: {beta: 1, rudder: 1}
        - coefficient: -3.639098970953056
          powers: {beta: 5, rudder: 1}
        - coefficient: 43.807487012975116
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -6.4922183486525045
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -56.61754773147984
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 2.651600042450816
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: 12.593845376740292
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.9838537281703512
          powers: {beta: 1, rudder: 1}
        - coefficient: -15.325359310513504
          powers: {beta: 5, rudder: 1}
        - coefficient: 64.6730037538444
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -10.483914225469348
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -75.19969546384932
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
      blend: compact
      hold: rational
    - kind: blended
      name: Cl_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.016332569173667516
          powers: {rudder: 1}
        - coefficient: -0.01747772266037146
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.016565495732808497
          powers: {rudder: 1}
        - coefficient: -0.017536243340675453
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.01584455224134692
          powers: {rudder: 1}
        - coefficient: -0.019309995931988056
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.014207696930221373
          powers: {rudder: 1}
        - coefficient: -0.011834020706050826
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.012144537614066553
          powers: {rudder: 1}
        - coefficient: -0.008545144373549987
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.010682172122971057
          powers: {rudder: 1}
        - coefficient: -0.004708172754322121
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.011272706371979429
          powers: {rudder: 1}
        - coefficient: -0.012889099965929145
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.007373743965784527
          powers: {rudder: 1}
        - coefficient: -0.04564580418170918
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.008481421838249504
          powers: {beta: 2, rudder: 1}
      - - coefficient: 0.003967234890513861
          powers: {rudder: 1}
        - coefficient: -4.724273721940348
          powers: {alpha: 3, rudder: 1}
        - coefficient: -6.354266759588648
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 0.018560909184407132
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.10000141153520946
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.29559099469957784
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.0014580860394989036
          powers: {rudder: 1}
        - coefficient: 0.20674123626641816
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 4.914017678460679
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.7753309286027458
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.5711622193310456
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 1132.3598973763671
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 28.67265849478112
          powers: {alpha: 3, rudder: 1}
        - coefficient: 0.2282876696487161
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.018871722897226224
          powers: {rudder: 1}
        - coefficient: -0.2971437488824963
          powers: {beta: 4, rudder: 1}
        - coefficient: -772.4028879802612
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 1.117882245009779
          powers: {alpha: 2, rudder: 1}
        - coefficient: -11.479182474628628
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 2.310044904877525
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -0.1546851739581129
          powers: {alpha: 1, rudder: 1}
        - coefficient: -3.892301053617384
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: -6.323022710744913
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.38887277486375954
          powers: {alpha: 1, rudder: 1}
        - coefficient: 37.65889257438453
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.010561718474867659
          powers: {rudder: 1}
        - coefficient: 0.27099319084337425
          powers: {beta: 2, rudder: 1}
        - coefficient: 2.133271694901599
          powers: {alpha: 2, rudder: 1}
        - coefficient: -23.554316422223213
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 7.265732213128963
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.5657195919746678
          powers: {beta: 4, rudder: 1}
      - - coefficient: 0.8247443294162577
          powers: {beta: 4, rudder: 1}
        - coefficient: 10.059793584922115
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.08417419068304106
          powers: {rudder: 1}
        - coefficient: 0.7028808878985134
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.9251164428169997
          powers: {beta: 2, rudder: 1}
        - coefficient: -8.520554418726014
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -1.5292067637671747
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
      name: Cl_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.007941356167607648
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.011776674792060612
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.015295375834854217
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.007927490136880658
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.050396082356163226
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 0.009218052921525322
          powers: {beta: 3, rudder: 1}
      - []
      - - coefficient: 0.0036599126879453396
          powers: {beta: 1, rudder: 1}
      - []
      - []
      - - coefficient: 0.003927926576855578
          powers: {beta: 1, rudder: 1}
      - - coefficient: -82.30135406631723
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 47.29566162493744
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 34.06899046868607
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -0.7143933052423427
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.4095959290181609
          powers: {beta: 3, rudder: 1}
        - coefficient: -15.442245139150968
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 8.803042056330101
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.9132737876460949
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: -0.08919573775900129
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.7748981167787519
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -3.797877656819407
          powers: {beta: 5, rudder: 1}
        - coefficient: 2.3874898137474196
          powers: {beta: 3, rudder: 1}
        - coefficient: 173.3941905657147
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -109.24504524494746
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 8.339184639705309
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
      name: Cl_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.007941356167607648
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.011776674792060612
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.015295375834854217
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.007927490136880658
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.050396082356163226
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: -0.009218052921525322
          powers: {beta: 3, rudder: 1}
      - []
      - - coefficient: -0.0036599126879453396
          powers: {beta: 1, rudder: 1}
      - []
      - []
      - - coefficient: -0.003927926576855578
          powers: {beta: 1, rudder: 1}
      - - coefficient: 82.30135406631723
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -47.29566162493744
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -34.06899046868607
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 0.7143933052423427
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.4095959290181609
          powers: {beta: 3, rudder: 1}
        - coefficient: 15.442245139150968
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -8.803042056330101
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.9132737876460949
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: 0.08919573775900129
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.7748981167787519
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 3.797877656819407
          powers: {beta: 5, rudder: 1}
        - coefficient: -2.3874898137474196
          powers: {beta: 3, rudder: 1}
        - coefficient: -173.3941905657147
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 109.24504524494746
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -8.339184639705309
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
      name: Cl_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.3324970529224854
          powers: {p_hat: 1}
        - coefficient: 187.08204936157975
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -28.119786950781968
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: -0.35694840264509414
          powers: {p_hat: 1}
        - coefficient: 0.5565096574910637
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 7.0893275018776025
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -119.62967400210128
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 9.80468010782672
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 4352.426568638864
          powers: {alpha: 3, p_hat: 3}
        - coefficient: -586.3290705422427
          powers: {alpha: 1, p_hat: 5}
        - coefficient: -260274.9785410571
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 473.7303352783428
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -28329.197655992204
          powers: {alpha: 2, p_hat: 5}
      - - coefficient: -22.05965559116534
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 3.6777762892830985
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -0.05096063992913168
          powers: {p_hat: 1}
        - coefficient: -354.9727991843875
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 705.9466577673797
          powers: {p_hat: 7}
        - coefficient: -23.10297986672169
          powers: {p_hat: 5}
        - coefficient: 0.23241208999277504
          powers: {p_hat: 3}
        - coefficient: -460.301755736845
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -43072.475047524684
          powers: {alpha: 2, p_hat: 5}
        - coefficient: 5415639.63423931
          powers: {alpha: 2, p_hat: 7}
      - - coefficient: -0.09994014599482769
          powers: {p_hat: 1}
        - coefficient: -1.4276978404442962
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 302.5620187724808
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -13.75126981819885
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -37.255430484452965
          powers: {p_hat: 5}
        - coefficient: -0.05926900891425488
          powers: {p_hat: 3}
        - coefficient: 3127.4686640287773
          powers: {p_hat: 7}
        - coefficient: -781.8711742462018
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 305095.4511630323
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -19816034.228793647
          powers: {alpha: 2, p_hat: 7}
      - - coefficient: -0.24003352930692184
          powers: {p_hat: 1}
        - coefficient: 12.982230656401462
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -406932095.56312406
          powers: {alpha: 3, p_hat: 7}
        - coefficient: -77.8760228182027
          powers: {alpha: 3, p_hat: 2}
        - coefficient: -4.635595727899562
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 0.27070330808291587
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -59070.05312980789
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 8833188.080501651
          powers: {alpha: 3, p_hat: 5}
        - coefficient: -2242.0105678054965
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 133823.1281066018
          powers: {alpha: 2, p_hat: 5}
      - - coefficient: -0.14224947208998584
          powers: {p_hat: 1}
        - coefficient: 0.32291398999355636
          powers: {p_hat: 2}
        - coefficient: 1.7645008258557915
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -2096054.4634639656
          powers: {alpha: 1, p_hat: 7}
        - coefficient: 3.167197646162081
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -11.952667649080182
          powers: {p_hat: 3}
        - coefficient: 753.5499365962231
          powers: {p_hat: 5}
        - coefficient: 353.999772310124
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -617.0788895419985
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 66210.40426524183
          powers: {alpha: 1, p_hat: 5}
      - - coefficient: 0.0944319628244244
          powers: {p_hat: 1}
        - coefficient: 0.5542789103155411
          powers: {p_hat: 2}
        - coefficient: -107.09166702091966
          powers: {p_hat: 3}
        - coefficient: 12299.290238791853
          powers: {p_hat: 5}
        - coefficient: 157.72409054868575
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -47462.47516257388
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 3308308.8287319895
          powers: {alpha: 3, p_hat: 5}
        - coefficient: -441626.0698589921
          powers: {p_hat: 7}
        - coefficient: -9.254717991501257
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -0.39283053972706883
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: -119.16433096883797
          powers: {p_hat: 3}
        - coefficient: 0.627875842382232
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -472742.38843658724
          powers: {p_hat: 7}
        - coefficient: 0.3297427282455131
          powers: {p_hat: 2}
        - coefficient: 0.16515982792520983
          powers: {p_hat: 1}
        - coefficient: 13246.197674099063
          powers: {p_hat: 5}
        - coefficient: -2.269361684986343
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -412.7543351987711
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 4695.52834040095
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 12912.888236632802
          powers: {alpha: 2, p_hat: 5}
      - - coefficient: -111.92211123324422
          powers: {p_hat: 3}
        - coefficient: 0.5773766641053969
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 0.2245065765255463
          powers: {p_hat: 1}
        - coefficient: 11906.083594021782
          powers: {p_hat: 5}
        - coefficient: 0.17841613470790174
          powers: {p_hat: 2}
        - coefficient: -415216.51856834086
          powers: {p_hat: 7}
        - coefficient: -0.6895125968885086
          powers: {alpha: 1, p_hat: 2}
      - - coefficient: 0.6373813544518026
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 12204.460994445766
          powers: {p_hat: 5}
        - coefficient: 0.30930457469467454
          powers: {p_hat: 1}
        - coefficient: -115.92910470472793
          powers: {p_hat: 3}
        - coefficient: -423740.30124343844
          powers: {p_hat: 7}
        - coefficient: 0.0858369347599866
          powers: {p_hat: 2}
        - coefficient: -16.15518876320906
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -0.22624699430050021
          powers: {alpha: 1, p_hat: 2}
      - - coefficient: 0.40302003882685594
          powers: {p_hat: 1}
        - coefficient: -125.2464375282278
          powers: {p_hat: 3}
        - coefficient: 12920.772032261286
          powers: {p_hat: 5}
        - coefficient: 0.6135556177331801
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -443830.36264994054
          powers: {p_hat: 7}
        - coefficient: -18.640454479796436
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -0.768418192916784
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: 0.47518664908488895
          powers: {p_hat: 1}
        - coefficient: -132.18152869185712
          powers: {p_hat: 3}
        - coefficient: 13662.822822408625
          powers: {p_hat: 5}
        - coefficient: 0.3748819414389511
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -469861.4723817161
          powers: {p_hat: 7}
        - coefficient: 0.20956678093240635
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: 0.5327369558447406
          powers: {p_hat: 1}
        - coefficient: -140.4106981735062
          powers: {p_hat: 3}
        - coefficient: 14520.708981996757
          powers: {p_hat: 5}
        - coefficient: -2.5334565633047488
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -499754.7419493744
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 1.558443811924211
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.13071762303440734
          powers: {r_hat: 1}
        - coefficient: 0.8222250164568676
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -8.843732227299
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 0.33665935901969435
          powers: {r_hat: 1}
        - coefficient: 1.3960920647323942
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -15.913055220147793
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -149.0862333091545
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 0.005536902723750959
          powers: {r_hat: 7}
        - coefficient: -0.00012842556299182112
          powers: {r_hat: 5}
        - coefficient: 8.762516231993513e-07
          powers: {r_hat: 3}
        - coefficient: -0.0005393090500355117
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 0.07904292110899831
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -3.407847489190552
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: 0.3845308995687037
          powers: {r_hat: 1}
        - coefficient: 0.25142639974081954
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.437890511604065
          powers: {r_hat: 1}
        - coefficient: -0.09498705729637705
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 0.1688871575452522
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -60700.220683158856
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 15219915.801463962
          powers: {alpha: 3, r_hat: 5}
        - coefficient: -37.06836289032206
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -900816802.636555
          powers: {alpha: 3, r_hat: 7}
        - coefficient: 865583.7705340232
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -52617084.51461642
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -3246.33712217161
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: 0.19527648149547305
          powers: {r_hat: 1}
        - coefficient: -1.9911874101963023
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -998454654.9212418
          powers: {alpha: 3, r_hat: 7}
        - coefficient: 423.31894626444756
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -29196.695479600923
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -4628.759245961903
          powers: {r_hat: 5}
        - coefficient: -73110.92552791297
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 17020484.272951584
          powers: {alpha: 3, r_hat: 5}
        - coefficient: 179860.08711889051
          powers: {r_hat: 7}
        - coefficient: 34.408374980952075
          powers: {r_hat: 3}
      - - coefficient: -0.8571582432857634
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -0.049053407587787076
          powers: {r_hat: 1}
        - coefficient: 662165.4817820109
          powers: {r_hat: 7}
        - coefficient: -30892.13821938529
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -1668359.0930009058
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 121.81993020935695
          powers: {r_hat: 3}
        - coefficient: -17660.22213820409
          powers: {r_hat: 5}
        - coefficient: 5399.761410153341
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 2.487424771506743
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 89327375.54532875
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: 27.048888142515466
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -27785.479794517523
          powers: {r_hat: 5}
        - coefficient: -2.415455253001847
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -384.33693038641564
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -48514.07709667176
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 165.20033947552733
          powers: {r_hat: 3}
        - coefficient: 1103369.3010709356
          powers: {r_hat: 7}
        - coefficient: -0.2545570952000279
          powers: {r_hat: 1}
        - coefficient: 14.931258296643708
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 10570389.316317165
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: 91.80694158271933
          powers: {r_hat: 3}
        - coefficient: -845.0196002221008
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 8.094571828800051
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 1463371.687835799
          powers: {alpha: 1, r_hat: 7}
        - coefficient: -0.30020800766570865
          powers: {r_hat: 1}
        - coefficient: -25840.00638241487
          powers: {r_hat: 5}
        - coefficient: 1119195.3795477804
          powers: {r_hat: 7}
        - coefficient: -12.61069121536757
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 60617.71870037849
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 749.93366477255
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: 0.16654911665563282
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -116.85110432666919
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 3274.081359845183
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -0.2642559483429456
          powers: {r_hat: 1}
        - coefficient: 4998.667186990432
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -1437.966494881505
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -9759630.070204034
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -25587.64779287838
          powers: {r_hat: 5}
        - coefficient: -0.3325173956733381
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 1265497.96133488
          powers: {r_hat: 7}
      - - coefficient: -13.94262521040242
          powers: {r_hat: 3}
        - coefficient: -0.24164896710253503
          powers: {r_hat: 1}
        - coefficient: 1165862.9893852996
          powers: {r_hat: 7}
        - coefficient: -23380.44030192308
          powers: {r_hat: 5}
        - coefficient: 8982.237226745689
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -1254.0570448354486
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 25.488840803540395
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -39599465.747014955
          powers: {alpha: 3, r_hat: 7}
        - coefficient: 4109449.7103983653
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -1340.597080370532
          powers: {alpha: 1, r_hat: 5}
      - - coefficient: -13.10985438121165
          powers: {r_hat: 3}
        - coefficient: -0.24307740363174052
          powers: {r_hat: 1}
        - coefficient: 1176965.6058910443
          powers: {r_hat: 7}
        - coefficient: -23589.75743587243
          powers: {r_hat: 5}
        - coefficient: -0.03244344676113384
          powers: {r_hat: 2}
        - coefficient: 6.689869703088507
          powers: {r_hat: 4}
        - coefficient: -329.78939118766135
          powers: {r_hat: 6}
        - coefficient: -0.09261117508965695
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 323.03646468987785
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -2670.07064974911
          powers: {alpha: 2, r_hat: 5}
      - - coefficient: -13.110933458660815
          powers: {r_hat: 3}
        - coefficient: -0.2429148956724418
          powers: {r_hat: 1}
        - coefficient: 1176216.9907683907
          powers: {r_hat: 7}
        - coefficient: -23575.841256824886
          powers: {r_hat: 5}
        - coefficient: -0.02842582955845174
          powers: {r_hat: 2}
        - coefficient: 5.861433287652471
          powers: {r_hat: 4}
        - coefficient: -288.9501028979871
          powers: {r_hat: 6}
        - coefficient: -760.178594579844
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -454.04853505469436
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -9.827979038233895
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
    Cm:
    - kind: blended
      name: Cm_static
      blend_input: alpha
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988, 0.6981317007977318, 0.9599310885968813, 1.2217304763960306, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.3133012335873357
          powers: {}
        - coefficient: -0.41703773664158517
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.9045188294172344
          powers: {alpha: 1}
        - coefficient: -0.9775060348947616
          powers: {beta: 2}
        - coefficient: 0.5815652927007444
          powers: {beta: 4}
        - coefficient: 3.923939554066703
          powers: {alpha: 2}
        - coefficient: -106.67301522580793
          powers: {alpha: 3, beta: 2}
        - coefficient: 24.538653111209122
          powers: {alpha: 2, beta: 4}
      - - coefficient: -1.5622515615050767
          powers: {alpha: 1}
        - coefficient: 0.6989357753156127
          powers: {beta: 4}
        - coefficient: 0.10225444957986916
          powers: {}
        - coefficient: -1.0576757648338169
          powers: {beta: 2}
        - coefficient: -1.1362227331188048
          powers: {alpha: 1, beta: 2}
        - coefficient: -4.1882779117444295
          powers: {alpha: 2}
        - coefficient: 835.2457217364241
          powers: {alpha: 3, beta: 6}
        - coefficient: 10.88115327886316
          powers: {alpha: 2, beta: 2}
        - coefficient: -792.7060513706184
          powers: {alpha: 3, beta: 4}
        - coefficient: -49.88241176398426
          powers: {alpha: 3}
        - coefficient: 0.22436088380311897
          powers: {alpha: 1, beta: 6}
        - coefficient: 203.75628705769617
          powers: {alpha: 3, beta: 2}
        - coefficient: 41.23301334992129
          powers: {alpha: 2, beta: 6}
        - coefficient: -0.052669887586628786
          powers: {beta: 6}
        - coefficient: 0.9021020962316667
          powers: {alpha: 1, beta: 4}
        - coefficient: -55.30798242338623
          powers: {alpha: 2, beta: 4}
        - coefficient: 5.474218842614068e-05
          powers: {beta: 5}
        - coefficient: -2.7689764942287615e-05
          powers: {beta: 3}
        - coefficient: 4.423203201919844e-07
          powers: {beta: 1}
        - coefficient: -0.0005261685650422322
          powers: {alpha: 2, beta: 1}
        - coefficient: -0.0008794031480960177
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.0016908711595660692
          powers: {alpha: 1, beta: 5}
      - - coefficient: -1.05423379671427
          powers: {beta: 2}
        - coefficient: -1.4174313509450178
          powers: {alpha: 1}
        - coefficient: 0.6621187793766714
          powers: {beta: 4}
        - coefficient: -0.011106280310114663
          powers: {}
        - coefficient: 18.727804064763614
          powers: {alpha: 2}
        - coefficient: -0.8050301811907078
          powers: {alpha: 1, beta: 2}
        - coefficient: 1.3161600745472672
          powers: {alpha: 1, beta: 4}
        - coefficient: 232.94671348625178
          powers: {alpha: 3}
        - coefficient: 2801.4914728889753
          powers: {alpha: 3, beta: 4}
        - coefficient: -157.50249353366152
          powers: {alpha: 2, beta: 2}
        - coefficient: 284.89733054713355
          powers: {alpha: 2, beta: 4}
        - coefficient: -1832.2136043852774
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.0445960817494794
          powers: {beta: 6}
        - coefficient: -0.3954908641050235
          powers: {alpha: 1, beta: 6}
        - coefficient: -104.99201170328305
          powers: {alpha: 2, beta: 6}
        - coefficient: -343.3935773867351
          powers: {alpha: 3, beta: 6}
        - coefficient: -0.7050269413223675
          powers: {alpha: 2, beta: 3}
        - coefficient: 1.4480609798374902
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.0007667561018075286
          powers: {alpha: 2, beta: 1}
        - coefficient: -21.71673440762973
          powers: {alpha: 3, beta: 3}
        - coefficient: 44.42847278106288
          powers: {alpha: 3, beta: 5}
        - coefficient: 0.0207837931530487
          powers: {alpha: 3, beta: 1}
      - - coefficient: -1.1888706443376327
          powers: {beta: 2}
        - coefficient: -0.05213949407881862
          powers: {}
        - coefficient: -0.9013866937879484
          powers: {alpha: 1}
        - coefficient: 0.8756935587001069
          powers: {beta: 4}
        - coefficient: -6.188788205883062
          powers: {alpha: 1, beta: 2}
        - coefficient: 12.10264892130503
          powers: {alpha: 1, beta: 4}
        - coefficient: 51.286398878133426
          powers: {alpha: 2, beta: 6}
        - coefficient: 13.89734574406681
          powers: {alpha: 2}
        - coefficient: -80.12745772633846
          powers: {alpha: 2, beta: 2}
        - coefficient: 544.3632943114491
          powers: {alpha: 3}
        - coefficient: 243.71840680305604
          powers: {alpha: 2, beta: 4}
        - coefficient: -2288.9841468748036
          powers: {alpha: 3, beta: 6}
        - coefficient: -0.06023731930118508
          powers: {beta: 6}
        - coefficient: -15.345165502741361
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.7265491450578445
          powers: {alpha: 1, beta: 6}
        - coefficient: 1761.7954268236676
          powers: {alpha: 3, beta: 4}
        - coefficient: 1.2876427322367443e-05
          powers: {beta: 5}
        - coefficient: 185.6983988696163
          powers: {alpha: 3, beta: 5}
        - coefficient: -89.13188618777936
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.049561621822365245
          powers: {alpha: 3, beta: 1}
        - coefficient: 0.014740206815789301
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.007066468007729943
          powers: {alpha: 1, beta: 3}
      - - coefficient: -1.504462918903868
          powers: {beta: 2}
        - coefficient: -0.08055982950038056
          powers: {}
        - coefficient: 1.5245516415254117
          powers: {beta: 4}
        - coefficient: -0.9088233062216154
          powers: {alpha: 1}
        - coefficient: -11.399630268680703
          powers: {alpha: 1, beta: 2}
        - coefficient: 22.315708217897573
          powers: {alpha: 1, beta: 4}
        - coefficient: -24.15319029107417
          powers: {alpha: 2, beta: 2}
        - coefficient: 23.60048102183479
          powers: {alpha: 2, beta: 4}
        - coefficient: -1097.8525788938828
          powers: {alpha: 3}
        - coefficient: -0.09450144731167899
          powers: {beta: 6}
        - coefficient: -1.2783673790583356
          powers: {alpha: 1, beta: 6}
        - coefficient: 9619.60751232733
          powers: {alpha: 3, beta: 2}
        - coefficient: -17629.530949934917
          powers: {alpha: 3, beta: 4}
        - coefficient: -29.782992348164967
          powers: {alpha: 2}
        - coefficient: -7.558775435825575
          powers: {alpha: 2, beta: 6}
        - coefficient: 1927.5188168998175
          powers: {alpha: 3, beta: 6}
        - coefficient: 9.767480370858323e-05
          powers: {beta: 5}
        - coefficient: -4.611092587741385e-05
          powers: {beta: 3}
        - coefficient: 5.160795472137057e-09
          powers: {beta: 1}
        - coefficient: -6.544156137861462
          powers: {alpha: 2, beta: 5}
        - coefficient: 3.120088991042666
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.0006642573051271874
          powers: {alpha: 2, beta: 1}
      - - coefficient: -1.9626562350523573
          powers: {beta: 2}
        - coefficient: -0.11264358659605857
          powers: {}
        - coefficient: 2.3904119769144576
          powers: {beta: 4}
        - coefficient: -0.6075825974329602
          powers: {alpha: 1}
        - coefficient: 93.91814834062143
          powers: {alpha: 2}
        - coefficient: -468.40895861084596
          powers: {alpha: 2, beta: 2}
        - coefficient: 848.3566385296808
          powers: {alpha: 3}
        - coefficient: -13.891783257445
          powers: {alpha: 1, beta: 2}
        - coefficient: 24.649771959979844
          powers: {alpha: 1, beta: 4}
        - coefficient: -11172.586046126738
          powers: {alpha: 3, beta: 2}
        - coefficient: -45.217735437789656
          powers: {alpha: 2, beta: 6}
        - coefficient: 19874.50202319328
          powers: {alpha: 3, beta: 4}
        - coefficient: 629.0822155614718
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.14284459634169697
          powers: {beta: 6}
        - coefficient: -1.339514295870286
          powers: {alpha: 1, beta: 6}
        - coefficient: -1250.2788643926804
          powers: {alpha: 3, beta: 6}
        - coefficient: -8.455003458651332e-09
          powers: {beta: 1}
        - coefficient: -0.0001525340828420858
          powers: {beta: 5}
        - coefficient: 7.306583507668312e-05
          powers: {beta: 3}
        - coefficient: 0.0004719559175737351
          powers: {alpha: 2, beta: 1}
        - coefficient: -4.216582612492275
          powers: {alpha: 2, beta: 3}
        - coefficient: 8.806244452748208
          powers: {alpha: 2, beta: 5}
      - - coefficient: -0.1626707114038292
          powers: {}
        - coefficient: -2.1941422920774087
          powers: {beta: 2}
        - coefficient: -3.261571234738608
          powers: {alpha: 1}
        - coefficient: 2.884317926687089
          powers: {beta: 4}
        - coefficient: 5.143586628363252
          powers: {alpha: 1, beta: 2}
        - coefficient: -157.46548871182702
          powers: {alpha: 2}
        - coefficient: 1262.4529565891858
          powers: {alpha: 2, beta: 2}
        - coefficient: -1896.4830850565957
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.261047289566854
          powers: {alpha: 1, beta: 4}
        - coefficient: -405.3033417947768
          powers: {alpha: 3}
        - coefficient: 566.017340420496
          powers: {alpha: 3, beta: 6}
        - coefficient: 7987.230392492033
          powers: {alpha: 3, beta: 2}
        - coefficient: -12619.129938809638
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.16986486859079594
          powers: {beta: 6}
        - coefficient: 112.99909037546274
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.06247706032483357
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.00017587934644378744
          powers: {beta: 5}
        - coefficient: 4.6622553539137845e-09
          powers: {beta: 1}
        - coefficient: -0.00025536320605433683
          powers: {alpha: 2, beta: 1}
        - coefficient: -11.029376315222349
          powers: {alpha: 2, beta: 5}
        - coefficient: 5.292122781490257
          powers: {alpha: 2, beta: 3}
        - coefficient: -8.4376356803617e-05
          powers: {beta: 3}
      - - coefficient: -0.3179326398779791
          powers: {}
        - coefficient: -1.4510900728070348
          powers: {beta: 2}
        - coefficient: -4.37979899290551
          powers: {alpha: 1}
        - coefficient: 1.8819994938915385
          powers: {beta: 4}
        - coefficient: 27.186123682772212
          powers: {alpha: 1, beta: 2}
        - coefficient: -41.29748917889143
          powers: {alpha: 1, beta: 4}
        - coefficient: 148.13051322742444
          powers: {alpha: 2}
        - coefficient: -1632.5531319096297
          powers: {alpha: 2, beta: 2}
        - coefficient: 2819.024181416416
          powers: {alpha: 2, beta: 4}
        - coefficient: -2182.6981472529196
          powers: {alpha: 3}
        - coefficient: 20007.682494952805
          powers: {alpha: 3, beta: 2}
        - coefficient: -33204.20680543954
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.11110077404161538
          powers: {beta: 6}
        - coefficient: 2.3739380505307612
          powers: {alpha: 1, beta: 6}
        - coefficient: 1874.145992867483
          powers: {alpha: 3, beta: 6}
        - coefficient: -157.78982316106743
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.00021205120812978459
          powers: {beta: 3}
        - coefficient: -0.0004411931730138898
          powers: {beta: 5}
        - coefficient: 4.725492075445224e-09
          powers: {beta: 1}
        - coefficient: 1.8454551378979234e-05
          powers: {alpha: 2, beta: 1}
        - coefficient: -6.90524580362991
          powers: {alpha: 2, beta: 3}
        - coefficient: 14.370618922108672
          powers: {alpha: 2, beta: 5}
      - - coefficient: -0.4541871395474794
          powers: {}
        - coefficient: -1.3224552321737926
          powers: {alpha: 1}
        - coefficient: -0.9800557375913038
          powers: {beta: 2}
        - coefficient: 1.3456411444347967
          powers: {beta: 4}
        - coefficient: -3.8966378232975276
          powers: {alpha: 1, beta: 2}
        - coefficient: 11.021629269404675
          powers: {alpha: 1, beta: 4}
        - coefficient: -19.58718927371324
          powers: {alpha: 2}
        - coefficient: 208.7692583166974
          powers: {alpha: 3}
        - coefficient: 321.0923591420119
          powers: {alpha: 2, beta: 2}
        - coefficient: -3955.6039307452065
          powers: {alpha: 3, beta: 2}
        - coefficient: 7245.116256544992
          powers: {alpha: 3, beta: 4}
        - coefficient: -587.4734590802973
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.07862143327536285
          powers: {beta: 6}
        - coefficient: -0.5867552367326523
          powers: {alpha: 1, beta: 6}
        - coefficient: -364.6942731136256
          powers: {alpha: 3, beta: 6}
        - coefficient: 32.89657284365238
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.001257829801275919
          powers: {beta: 5}
        - coefficient: -0.0006062597614358467
          powers: {beta: 3}
        - coefficient: -1.269975976051364e-09
          powers: {beta: 1}
        - coefficient: -1.0300019678801012e-06
          powers: {alpha: 2, beta: 1}
        - coefficient: 7.813852080338361
          powers: {alpha: 2, beta: 3}
        - coefficient: -16.25290811043597
          powers: {alpha: 2, beta: 5}
      - - coefficient: -0.5987079425746336
          powers: {}
        - coefficient: -1.6480413503946927
          powers: {alpha: 1}
        - coefficient: -0.3910051832177115
          powers: {beta: 2}
        - coefficient: 11.285170286673633
          powers: {alpha: 2}
        - coefficient: 0.4649569246242052
          powers: {beta: 4}
        - coefficient: 7.8211831457134675
          powers: {alpha: 1, beta: 2}
        - coefficient: -11.93954402919478
          powers: {alpha: 1, beta: 4}
        - coefficient: -82.8893244324263
          powers: {alpha: 2, beta: 2}
        - coefficient: -1.8404048068565595
          powers: {alpha: 3}
        - coefficient: -380.66788866420853
          powers: {alpha: 3, beta: 2}
        - coefficient: 786.5187912275117
          powers: {alpha: 3, beta: 4}
        - coefficient: 120.23295433055901
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.027559740544488003
          powers: {beta: 6}
        - coefficient: 0.685906621917481
          powers: {alpha: 1, beta: 6}
        - coefficient: -78.76078851270518
          powers: {alpha: 3, beta: 6}
        - coefficient: -10.424508809944799
          powers: {alpha: 2, beta: 6}
        - coefficient: 2.210653051337248e-10
          powers: {beta: 1}
        - coefficient: -0.0029466533757592952
          powers: {beta: 5}
        - coefficient: 0.0013965503335942333
          powers: {beta: 3}
        - coefficient: 17.52136622158139
          powers: {alpha: 2, beta: 5}
        - coefficient: -8.40944317627341
          powers: {alpha: 2, beta: 3}
        - coefficient: 2.3345006567742652e-07
          powers: {alpha: 2, beta: 1}
      - - coefficient: -0.6691498593607291
          powers: {}
        - coefficient: -0.15232665810517307
          powers: {alpha: 1}
        - coefficient: -0.23443642992526584
          powers: {beta: 2}
        - coefficient: 0.45063885184620894
          powers: {alpha: 2}
        - coefficient: 7.9748057500818685
          powers: {alpha: 3}
        - coefficient: -1.3492053099513037
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.14087802834948354
          powers: {beta: 4}
        - coefficient: -64.28127348004531
          powers: {alpha: 3, beta: 2}
        - coefficient: -2.48945419292678
          powers: {alpha: 2, beta: 2}
        - coefficient: 10.821265188664759
          powers: {alpha: 2, beta: 4}
        - coefficient: 78.74166101571963
          powers: {alpha: 3, beta: 4}
        - coefficient: 102.95975318220422
          powers: {alpha: 3, beta: 5}
        - coefficient: -58.4627080451833
          powers: {alpha: 3, beta: 3}
        - coefficient: -10.454984642772978
          powers: {alpha: 3, beta: 6}
        - coefficient: 0.5351915081884827
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.26282262153297575
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.011109233734641453
          powers: {beta: 6}
        - coefficient: -0.30336600695786226
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.02716422885858677
          powers: {alpha: 1, beta: 6}
        - coefficient: 0.00016769087082324792
          powers: {beta: 3}
        - coefficient: -0.6608998565938298
          powers: {alpha: 2, beta: 3}
        - coefficient: 4.054596301011265
          powers: {alpha: 2, beta: 6}
      - - coefficient: -0.7299434508968006
          powers: {}
        - coefficient: -0.483533517883389
          powers: {alpha: 1}
        - coefficient: -0.20726043126924698
          powers: {beta: 2}
        - coefficient: -1.176528996655216
          powers: {alpha: 2}
        - coefficient: -2.3132923025922367
          powers: {alpha: 2, beta: 4}
        - coefficient: 0.5741220546105189
          powers: {alpha: 1, beta: 2}
        - coefficient: -17.591993817860484
          powers: {alpha: 2, beta: 5}
        - coefficient: 9.545581030918461
          powers: {alpha: 3}
        - coefficient: -1.093446872418417
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.029404759601036046
          powers: {beta: 5}
        - coefficient: -11.981051319165802
          powers: {alpha: 3, beta: 4}
        - coefficient: 0.05092917966893284
          powers: {alpha: 1, beta: 6}
        - coefficient: 2.4165208736852795
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.47761324404159333
          powers: {alpha: 1, beta: 4}
        - coefficient: 4.55179546684105
          powers: {alpha: 2, beta: 2}
        - coefficient: -45.74915238425359
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.0027352192788433244
          powers: {beta: 3}
        - coefficient: 0.3697707910664979
          powers: {alpha: 1, beta: 3}
        - coefficient: 92.37689169632483
          powers: {alpha: 3, beta: 5}
        - coefficient: 9.390338370270149
          powers: {alpha: 2, beta: 3}
        - coefficient: -2.880669713797198
          powers: {alpha: 2, beta: 6}
        - coefficient: 9.548165696071248
          powers: {alpha: 3, beta: 6}
      - - coefficient: -0.9114930637915402
          powers: {}
        - coefficient: -0.9890382482183948
          powers: {alpha: 1}
        - coefficient: -0.2963954607448908
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.016819965532078384
          powers: {beta: 6}
        - coefficient: -0.8359791190078857
          powers: {alpha: 2}
        - coefficient: 0.523108852272747
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.044925078510629796
          powers: {beta: 3}
        - coefficient: -0.09732475592172975
          powers: {beta: 2}
        - coefficient: 14.357636132963878
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.007121601142288083
          powers: {alpha: 1, beta: 1}
        - coefficient: 2.644208630245536
          powers: {alpha: 3}
        - coefficient: 0.28696502410596936
          powers: {beta: 4}
        - coefficient: -0.05694129658181864
          powers: {alpha: 2, beta: 1}
        - coefficient: -6.625370358942176
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.23625335325791497
          powers: {beta: 5}
        - coefficient: -2.169829460426713
          powers: {alpha: 1, beta: 2}
        - coefficient: 7.133551317588313
          powers: {alpha: 1, beta: 4}
        - coefficient: -36.97675211963582
          powers: {alpha: 3, beta: 4}
        - coefficient: 36.53785189876815
          powers: {alpha: 2, beta: 4}
        - coefficient: -18.657260278256167
          powers: {alpha: 2, beta: 2}
        - coefficient: 12.404554603953153
          powers: {alpha: 2, beta: 5}
        - coefficient: -0.38681477748655624
          powers: {alpha: 1, beta: 3}
      - - coefficient: -1.2107102839407606
          powers: {}
        - coefficient: -1.2072449343200802
          powers: {alpha: 1}
        - coefficient: 2.2433656602114507
          powers: {beta: 4}
        - coefficient: 3.3601128774786453
          powers: {alpha: 1, beta: 4}
        - coefficient: -9.756578856416729
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.05940884245513652
          powers: {beta: 1}
        - coefficient: 2.444345717295467
          powers: {alpha: 1, beta: 2}
        - coefficient: -6.394991772457492
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.4229499742835058
          powers: {beta: 2}
        - coefficient: 3.79115977281359
          powers: {alpha: 2, beta: 1}
        - coefficient: -0.05375284149281699
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.05222401255683593
          powers: {beta: 5}
        - coefficient: 27.552119242455426
          powers: {alpha: 3}
        - coefficient: -0.1356014998416473
          powers: {alpha: 1, beta: 1}
        - coefficient: 17.833579684121307
          powers: {alpha: 3, beta: 1}
        - coefficient: 0.5914615133842467
          powers: {alpha: 1, beta: 5}
        - coefficient: -3.057089217440244
          powers: {alpha: 3, beta: 3}
        - coefficient: -175.29379737993625
          powers: {alpha: 3, beta: 2}
        - coefficient: 5.279227465979584
          powers: {alpha: 2}
        - coefficient: 0.2621369767941533
          powers: {alpha: 2, beta: 5}
        - coefficient: 103.46954852262417
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.11635083415548739
          powers: {beta: 6}
      - - coefficient: -1.504715381361742
          powers: {}
        - coefficient: 2.1613866473036203
          powers: {beta: 4}
        - coefficient: -2.5365736839500084
          powers: {alpha: 1}
        - coefficient: -6.752040536025198
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.11684595730950872
          powers: {alpha: 1, beta: 1}
        - coefficient: 8.397642282686814
          powers: {alpha: 3, beta: 5}
        - coefficient: 154.32764070212963
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.10512362666052961
          powers: {beta: 6}
        - coefficient: 13.601679230586125
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.8360001654552132
          powers: {beta: 2}
        - coefficient: -16.87525695947524
          powers: {alpha: 2, beta: 1}
        - coefficient: -24.900213945849522
          powers: {alpha: 2}
        - coefficient: -76.09470998583414
          powers: {alpha: 3}
        - coefficient: 574.0858985876775
          powers: {alpha: 3, beta: 2}
        - coefficient: -124.62885297613533
          powers: {alpha: 2, beta: 4}
        - coefficient: -27.50921018870688
          powers: {alpha: 3, beta: 3}
        - coefficient: -71.99509534742579
          powers: {alpha: 3, beta: 1}
        - coefficient: -0.003102629153511849
          powers: {beta: 1}
        - coefficient: -582.8051982242661
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.19977170990768015
          powers: {alpha: 1, beta: 3}
        - coefficient: -4.5212251385097
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.001578496918925169
          powers: {beta: 3}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.849981302626829
          powers: {elevator: 1}
        - coefficient: -12225.024105063068
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 2.5207078046683145
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.052635090457868
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3493.105991948391
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -5.9395476738300514
          powers: {beta: 4, elevator: 1}
        - coefficient: 6.864261124111816
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.4011553835229325
          powers: {beta: 1, elevator: 1}
        - coefficient: 45.35264496609635
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -215.41906552723995
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1158.7054138926871
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -4.918489958860907
          powers: {beta: 5, elevator: 1}
        - coefficient: 3.072129347720287
          powers: {beta: 3, elevator: 1}
        - coefficient: -1.0152227638178017
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 234.79347581929358
          powers: {alpha: 3, elevator: 1}
        - coefficient: -32.83914402290449
          powers: {alpha: 2, elevator: 1}
        - coefficient: -27.505241181670247
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -350.8491959816964
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 59.63869963738481
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -1207.9076204898067
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 2924.905152916931
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 6.605591258782963
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.5770729680758007
          powers: {elevator: 1}
        - coefficient: 0.5480514603804438
          powers: {beta: 6, elevator: 1}
        - coefficient: 1.2786804515021117
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.1296746442056733
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.7673990293912887
          powers: {beta: 5, elevator: 1}
        - coefficient: -5.826774410744782
          powers: {beta: 4, elevator: 1}
        - coefficient: 199.56695767645886
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 0.10120156331466118
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.681305245382513
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.5298117277888321
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.14682124000902644
          powers: {beta: 1, elevator: 1}
        - coefficient: -1427.0257772567693
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -12.97655249147201
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -10.939814234843093
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 5530.379988508523
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 15.969967450501127
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.9777573955323093
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -303.47776779094823
          powers: {alpha: 3, elevator: 1}
        - coefficient: -26.186210399469566
          powers: {alpha: 2, elevator: 1}
        - coefficient: -843.1683827488544
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 190.93175631135747
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1553.5401243664048
          powers: {alpha: 3, beta: 3, elevator: 1}
      - - coefficient: -0.37332081611785967
          powers: {elevator: 1}
        - coefficient: -23.992821743913193
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 1.4273571991372496
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.5339746802320318
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -1.4293024652368864
          powers: {beta: 5, elevator: 1}
        - coefficient: -138.16567152552813
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -35.44321132526284
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.26155958666643553
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.8459850672357951
          powers: {beta: 4, elevator: 1}
        - coefficient: -212.53841638935836
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 17.32380504893288
          powers: {alpha: 2, elevator: 1}
        - coefficient: 401.7636132496932
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1128.9719279418562
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -361.00776266321327
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -14.703892488261385
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.5033650638121725
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 70.50671547071457
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 4.610173560599197
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -84.53538344600263
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 208.09003540587932
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.4408068174911695
          powers: {beta: 3, elevator: 1}
        - coefficient: 154.491584317348
          powers: {alpha: 2, beta: 5, elevator: 1}
      - - coefficient: -0.33598277599253495
          powers: {elevator: 1}
        - coefficient: 21.099265874756586
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.15115622265509632
          powers: {beta: 6, elevator: 1}
        - coefficient: -24.9161103163772
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 4.382323552644411
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.9207879193942597
          powers: {beta: 2, elevator: 1}
        - coefficient: 1455.5358342268974
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.3843571341048946
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.0027664332535408107
          powers: {beta: 1, elevator: 1}
        - coefficient: 69.47080944411123
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -2.290179918937925
          powers: {beta: 4, elevator: 1}
        - coefficient: 67.86202485855966
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2068.2180947513093
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -101.86673734030902
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 0.26893062796125494
          powers: {beta: 5, elevator: 1}
        - coefficient: 174.74647576799939
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -21.90584853885409
          powers: {alpha: 2, elevator: 1}
        - coefficient: 224.5247259922115
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -0.04631848468660674
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -337.35977623978744
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.27085566552962365
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1067.8908949844786
          powers: {alpha: 3, beta: 3, elevator: 1}
      - - coefficient: -0.329545888904552
          powers: {elevator: 1}
        - coefficient: 19.91425282148375
          powers: {alpha: 2, elevator: 1}
        - coefficient: -307.68965144547127
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 404.19240898864086
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.21919311428789678
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.8545336476214018
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.78556819572326
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.2152856560533687
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.47223835267364883
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 799.7834519088443
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 422.35790788380535
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.16415251120316468
          powers: {beta: 3, elevator: 1}
        - coefficient: 62.340315197640685
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 2615.6475539887438
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 1.3619214446413772
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -59.9838353288644
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 0.043267063224901106
          powers: {beta: 5, elevator: 1}
        - coefficient: -146.45110018796848
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.2528476931637796
          powers: {beta: 6, elevator: 1}
        - coefficient: -3.666700906931883
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -1212.8957728298535
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -508.84338745635466
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -0.6288391392287396
          powers: {elevator: 1}
        - coefficient: 3.0144621562567413
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.5664568912366474
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.337897534858697
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.88399950901392
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.836612092116438
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.4406108804765618
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.9265791528567857
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.6187251098753844
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -9.707118133321263
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 148.12947515970555
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2200.400305240446
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 3208.1272541361013
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -1.2538080047208755
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 29.765100576613232
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 27.099233952635693
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 0.3430220209141344
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.6335768838646227
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 2.2979346446931013
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -0.06124569197160205
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -63.82266743612386
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -0.05888971982082896
          powers: {beta: 3, elevator: 1}
      - - coefficient: -0.7932739981435725
          powers: {elevator: 1}
        - coefficient: 3.6680116787303554
          powers: {beta: 2, elevator: 1}
        - coefficient: -5.334799084875541
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.8062161927611704
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.464967545205399
          powers: {beta: 5, elevator: 1}
        - coefficient: -10.740467488864766
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -27.464593841187916
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.3573350014386277
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 47.67435131817466
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 29.30467581423924
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -40.47098182078934
          powers: {alpha: 3, elevator: 1}
        - coefficient: 21.45461703207803
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.031444551891516674
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.1606856543179285
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 2.5241422928148296
          powers: {alpha: 2, elevator: 1}
        - coefficient: -133.19708275179778
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 5.146716258780291
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.14116330142912428
          powers: {beta: 3, elevator: 1}
        - coefficient: -1237.3845016442858
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 859.7143889557277
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 348.59949328952314
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 0.43431570953358095
          powers: {beta: 6, elevator: 1}
      - - coefficient: -0.8096045634449027
          powers: {elevator: 1}
        - coefficient: 1.0884065156779483
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.012343742720566
          powers: {beta: 5, elevator: 1}
        - coefficient: -21.005802205343056
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 31.405358888505592
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.9065318324621724
          powers: {beta: 4, elevator: 1}
        - coefficient: 87.83769001220095
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -158.42691764355249
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1626.0645337201922
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -2.637428706208898
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.06592635839849796
          powers: {beta: 1, elevator: 1}
        - coefficient: -1.078957259654671
          powers: {alpha: 1, elevator: 1}
        - coefficient: 166.906791522383
          powers: {alpha: 3, elevator: 1}
        - coefficient: -4.549814632474721
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.24590640136483857
          powers: {beta: 3, elevator: 1}
        - coefficient: -51.753579525423326
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -37.278499535172244
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 7.639702364598674
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 2.566619074261931
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 19.49509290002931
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -2253.6662163101305
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.8145410798729682
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.8133489007428829
          powers: {elevator: 1}
        - coefficient: -1.9653629760750653
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.4556606365042113
          powers: {beta: 2, elevator: 1}
        - coefficient: -7.18083129936358
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.45927993562110137
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1712.3154113635958
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -2646.204460334015
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.8172673247052387
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -190.45397744090494
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.036220025866609225
          powers: {beta: 1, elevator: 1}
        - coefficient: -5.120707160986121
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 12.747413644211461
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -0.36842314758342853
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.01103150833270701
          powers: {beta: 4, elevator: 1}
        - coefficient: 13.489355886599292
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.4752538010879428
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -59.16499833655936
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 0.2035636838747215
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.23976544321988041
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 21.370922067781905
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 0.06344912507217294
          powers: {beta: 3, elevator: 1}
        - coefficient: -236.24410493216266
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -0.68953354309695
          powers: {elevator: 1}
        - coefficient: -1.4196083243628383
          powers: {beta: 5, elevator: 1}
        - coefficient: -1432.275049660584
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 2.761153762066801
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2395508967332578
          powers: {alpha: 1, elevator: 1}
        - coefficient: -303.94212810783955
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 1439.2011860466698
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -123.51683909063189
          powers: {alpha: 3, elevator: 1}
        - coefficient: 15.935848583624331
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -2737.2435843602443
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.9050347522839561
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -1.1508938921402174
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.735709380729527
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 3.3626078769817487
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.4094335946853829
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.5364236881716922
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.29243328751099473
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.04475048229494982
          powers: {beta: 1, elevator: 1}
        - coefficient: -43.25939165945398
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1069.386749503418
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -7.469217989953737
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 8.777627225535692
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -0.7055019903417474
          powers: {elevator: 1}
        - coefficient: -44.55212803663342
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.4975949633875383
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.18553329077355352
          powers: {alpha: 1, elevator: 1}
        - coefficient: 32.73283092453855
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 158.84799179902814
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 7.360568195238158
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.239602950939889
          powers: {beta: 2, elevator: 1}
        - coefficient: 14.423290267456455
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 1.968431609751493
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.8955955552949179
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.11029797846299438
          powers: {beta: 1, elevator: 1}
        - coefficient: -1286.1539213352714
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 38.37464649934508
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.27173857773749
          powers: {beta: 4, elevator: 1}
        - coefficient: -86.5127122052498
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.020152126917577
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 41.29454912400705
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -203.84418652617546
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -0.7597829399775071
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -15.71592043013898
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 77.60093665542037
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.9509502428985057
          powers: {elevator: 1}
        - coefficient: -0.2691568709152036
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.0088605238369028
          powers: {beta: 3, elevator: 1}
        - coefficient: 1.1340404987399175
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 11.476057288902796
          powers: {alpha: 2, elevator: 1}
        - coefficient: -87.78820946620282
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 162.5227600158188
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2.880574907499602
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.32419940823529775
          powers: {alpha: 1, elevator: 1}
        - coefficient: 219.7329724526337
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2567.140097534807
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 4304.438629677757
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -1.928020394750966
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.10755671600689061
          powers: {beta: 1, elevator: 1}
        - coefficient: 34.567947574864
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -1.0570965064328257
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 1.627521913330907
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -15.416179498070846
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.09545393933125608
          powers: {beta: 2, elevator: 1}
        - coefficient: 7.711927433551728
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 21.88411834037661
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -14.684188684542553
          powers: {alpha: 2, beta: 5, elevator: 1}
      - - coefficient: -0.6215762269844867
          powers: {elevator: 1}
        - coefficient: -0.8219402076352086
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.754770691776781
          powers: {beta: 3, elevator: 1}
        - coefficient: 3.4446653014436435
          powers: {alpha: 1, elevator: 1}
        - coefficient: -27.439530142836432
          powers: {alpha: 2, elevator: 1}
        - coefficient: -5.148348557989254
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 71.73294910782133
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -3.5970554320225556
          powers: {beta: 2, elevator: 1}
        - coefficient: -31.912981802924822
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 10.929521884668915
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.433859978729009
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 407.74261508128745
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.0023626442207591533
          powers: {beta: 1, elevator: 1}
        - coefficient: -636.4672027396839
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -1255.3011245910309
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 174.94306392171362
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -333.0794079006939
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -0.46758811270302086
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 30.38630433607202
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.5360700039276457
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -59.06416246698794
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 1232.7520607729384
          powers: {alpha: 3, beta: 2, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.40527066421321184
          powers: {elevator: 1}
        - coefficient: -0.8286916172001539
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.148428904674783
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.575328382716179
          powers: {beta: 2, elevator: 1}
        - coefficient: 17.68754632017733
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 9.387857387408953
          powers: {beta: 4, elevator: 1}
        - coefficient: 4.254294071101153
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -19.96342924064627
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 4.248633578491478
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -15.426431362076087
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1953.5340835387533
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 6.173855480623588
          powers: {beta: 5, elevator: 1}
        - coefficient: -3.9153783140035734
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.4906108219935294
          powers: {beta: 1, elevator: 1}
        - coefficient: -82.05377956897836
          powers: {alpha: 2, elevator: 1}
        - coefficient: 253.47578644316712
          powers: {alpha: 3, elevator: 1}
        - coefficient: 77.94699945747806
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1129.5982489500404
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -4308.041367898329
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -281.5848348681319
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -1145.0983147521017
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 255.39902205850197
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.975890776540089
          powers: {elevator: 1}
        - coefficient: -303.7620505732316
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -3.1145276295853943
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.1080546255508015
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.861276911082779
          powers: {beta: 5, elevator: 1}
        - coefficient: 7.097818486639758
          powers: {beta: 4, elevator: 1}
        - coefficient: 76.41871001119988
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.1792315716840807
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.1934648188704834
          powers: {beta: 1, elevator: 1}
        - coefficient: -1233.4148867792906
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -208.05302445049182
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 99.77339778351526
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -722.8407385819295
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 261.7259998152735
          powers: {alpha: 3, elevator: 1}
        - coefficient: 2.308111421046079
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.9064512954409012
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 32.554182604835376
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -1091.027915239055
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -49.96919079993211
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 36.17853848370753
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 630.4719261384066
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -1078.6586028315062
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -1.1982310768738371
          powers: {elevator: 1}
        - coefficient: -4.73316999883814
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -1.268779298814681
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.0912393501937114
          powers: {beta: 5, elevator: 1}
        - coefficient: 85.66292698747016
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 17.547432606541367
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 38.46359583305354
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -54.52191912789466
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.16282534365833884
          powers: {beta: 1, elevator: 1}
        - coefficient: -78.54869286785184
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 24.26246101709447
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 804.4321570112639
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -1493.7412645674997
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 4.353001718304679
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.9620038806244895
          powers: {beta: 2, elevator: 1}
        - coefficient: -1233.9383211529341
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -2614.653889780216
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -8.047544549290304
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 440.46713854842005
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 521.3742006297325
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 117.91769864236363
          powers: {alpha: 3, elevator: 1}
        - coefficient: 86.32770499643385
          powers: {alpha: 2, beta: 1, elevator: 1}
      - - coefficient: -1.2724296172970186
          powers: {elevator: 1}
        - coefficient: -0.2199816241977619
          powers: {beta: 6, elevator: 1}
        - coefficient: 55.102099701082714
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.687485426307513
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.5767963486943704
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.904288607200391
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -5.143239610181036
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 211.71052962674761
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.016861995376886922
          powers: {beta: 3, elevator: 1}
        - coefficient: -444.4886231090265
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.9456487917964793
          powers: {beta: 4, elevator: 1}
        - coefficient: 858.2341969227534
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 3754.2298319518354
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -0.0010829053075316554
          powers: {beta: 1, elevator: 1}
        - coefficient: -90.62290396037943
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 0.20517213934601142
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -74.28165554621278
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -63.69665271762849
          powers: {alpha: 3, elevator: 1}
        - coefficient: -3876.209164713585
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.019389951557743406
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.47005111665619465
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.657171651454478
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.9853422430986558
          powers: {elevator: 1}
        - coefficient: 2.6181375645680034
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.4536656439532999
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -25.404026635930038
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.14150140438048397
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.7171954886137683
          powers: {beta: 2, elevator: 1}
        - coefficient: 397.82693635377586
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -8.725838328497934
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 3.336829653494196
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -1635.6128205739474
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 329.9617427166576
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -328.2278509213639
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -44.53731832186342
          powers: {alpha: 3, elevator: 1}
        - coefficient: -121.50306095904314
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -0.18714346356368974
          powers: {beta: 3, elevator: 1}
        - coefficient: 520.3226305166863
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 1.9753821275761196
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.06021845920369852
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 1.8991273911192514
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -6.432354202523895
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -1382.0254903474713
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 0.09376527715592424
          powers: {beta: 5, elevator: 1}
      - - coefficient: -0.20277240892098763
          powers: {elevator: 1}
        - coefficient: 3.600131655312145
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.315638139963403
          powers: {beta: 2, elevator: 1}
        - coefficient: 6.467601020217175
          powers: {beta: 4, elevator: 1}
        - coefficient: -20.75874942199232
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 29.044725126769084
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 11.609949243522692
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.4322281397121298
          powers: {beta: 5, elevator: 1}
        - coefficient: 16.9133685434841
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.2699212317795673
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -154.5356398123014
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2279.198354910315
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -3578.7114011121034
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -33.70808081226253
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -88.93781129893316
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.012381316803657599
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.17156908640806232
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.25852939718214774
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -0.4868437364769948
          powers: {beta: 6, elevator: 1}
        - coefficient: 90.44124754797726
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -41.71251671478825
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -2.3372525863358655
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -6.456877577628392
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.198290817143145
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.34911058841924236
          powers: {elevator: 1}
        - coefficient: 9.334089839941731
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.4232168702770092
          powers: {beta: 5, elevator: 1}
        - coefficient: 24.69661881282113
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1.7454306211923019
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -60.59327718672458
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 10.236035045064064
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 19.120098687493638
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -25.3719407544812
          powers: {alpha: 3, elevator: 1}
        - coefficient: -18.66315509109595
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -44.53543432296993
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -4.227713271404443
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.035205367770368534
          powers: {beta: 1, elevator: 1}
        - coefficient: -321.66354664428667
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.03244988225287455
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.7150579580671896
          powers: {beta: 6, elevator: 1}
        - coefficient: -13.413246811288044
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.06034717907316206
          powers: {beta: 3, elevator: 1}
        - coefficient: 366.15342254604747
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 182.18585962561315
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: 0.6424116544751085
          powers: {elevator: 1}
        - coefficient: -4.427106600562814
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.2334406786482064
          powers: {alpha: 1, elevator: 1}
        - coefficient: 5.101517948899926
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.9921453551553803
          powers: {beta: 5, elevator: 1}
        - coefficient: -8.192035821379461
          powers: {alpha: 2, elevator: 1}
        - coefficient: -618.1765978730481
          powers: {alpha: 3, elevator: 1}
        - coefficient: 19.14976389195684
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -33.635195042166174
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 4.413564012301017
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.28559705668331326
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.061678097942920715
          powers: {beta: 1, elevator: 1}
        - coefficient: -165.73785414617026
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -1798.8651342018948
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 317.5129496937261
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -2.2856890977995272
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 3927.2361225936916
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.1748915268459376
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.3240507256544611
          powers: {beta: 6, elevator: 1}
        - coefficient: -23.17970089399794
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -0.8086582033378444
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 3.3355660834884002
          powers: {alpha: 1, beta: 3, elevator: 1}
      - - coefficient: 0.6101981405294135
          powers: {elevator: 1}
        - coefficient: -3.9684224666423087
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.9367250796836561
          powers: {beta: 5, elevator: 1}
        - coefficient: 4.7198916851010475
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.8811957922882736
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2819.6104361210537
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 22.58059031337478
          powers: {alpha: 2, elevator: 1}
        - coefficient: 226.90324793698676
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.7558549073561421
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 5746.907607312957
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 3.095968791277649
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.06486873236837949
          powers: {beta: 1, elevator: 1}
        - coefficient: 63.615298330192346
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -0.8451198205247411
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -266.61426812246367
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 40.19556696560874
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -310.8058463837211
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -2542.9651326140884
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -0.003965262142235892
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 1115.5008858138015
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 0.1074871827604651
          powers: {beta: 3, elevator: 1}
        - coefficient: 9.57392948198811
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.4115208656025125
          powers: {elevator: 1}
        - coefficient: -2.4768362926593213
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.4280153014167027
          powers: {beta: 5, elevator: 1}
        - coefficient: 2.660784730616285
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.9386926795207577
          powers: {alpha: 2, elevator: 1}
        - coefficient: 7.510711840819495
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.59184810452943
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 133.96558899303787
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.1240348410858319
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.0799683313357284
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.4216388440887358
          powers: {beta: 3, elevator: 1}
        - coefficient: -10.639573789687965
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 10.294608937592232
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -2.186406978660914
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 1285.6435883170354
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -231.87299224916617
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -12.817980809806679
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 0.6453701239155556
          powers: {alpha: 1, elevator: 1}
        - coefficient: -6.630670722726669
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 432.33049097939556
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -254.32003657409325
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 172.33232502224476
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 0.48410715805341814
          powers: {elevator: 1}
        - coefficient: -1.0497147320722562
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.5031840835662328
          powers: {beta: 5, elevator: 1}
        - coefficient: -25.039044780693015
          powers: {alpha: 2, elevator: 1}
        - coefficient: 2365.043466103307
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -1843.1734556433757
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.32270124176718956
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 19.829047745704997
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -322.8423054474556
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.009445774932631035
          powers: {alpha: 1, elevator: 1}
        - coefficient: -5.853795690234386
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.23209822406010172
          powers: {beta: 1, elevator: 1}
        - coefficient: 1.212168282297078
          powers: {beta: 3, elevator: 1}
        - coefficient: -40.23462326477173
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -1005.0282236555927
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -48.797208065048274
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 1716.3158198702338
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 15.163258768964853
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -10.483840080516444
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.2331407013304061
          powers: {beta: 4, elevator: 1}
        - coefficient: 201.89108857144072
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 62.79775388347952
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -6.240856303920891
          powers: {alpha: 1, elevator: 1}
        - coefficient: 41.406421442398816
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -53.04599297244156
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -11.30257668222113
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 240.50260378579128
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -0.014655035940653522
          powers: {beta: 2, elevator: 1}
        - coefficient: -53.19712423625263
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.37965772595567693
          powers: {elevator: 1}
        - coefficient: 393.75112775898504
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -750.987683452938
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -432.9505016321359
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2.305155376457584
          powers: {beta: 4, elevator: 1}
        - coefficient: 2392.840943708004
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 3306.490467764901
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -6768.395040026067
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.18431121457396493
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 2.666444560954353
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 1.1905573698975773
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.2139768405829826
          powers: {beta: 1, elevator: 1}
        - coefficient: -5.010462125533824
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 8.336424534792593
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -45.015347690189785
          powers: {alpha: 3, beta: 1, elevator: 1}
      - - coefficient: 465.62494841251845
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.300747264254362
          powers: {elevator: 1}
        - coefficient: -10.750780826489
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.002682914383132548
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.7541020928493208
          powers: {beta: 3, elevator: 1}
        - coefficient: 11.907738065168534
          powers: {beta: 2, elevator: 1}
        - coefficient: -21.957336018795694
          powers: {beta: 4, elevator: 1}
        - coefficient: -891.5898553387176
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -2242.411626686789
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 2540.525877649501
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 1205.103057716602
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 81.58846718306351
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -154.88404355078632
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.4387824567926883
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.19681171352212248
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 141.34179113825826
          powers: {alpha: 2, elevator: 1}
        - coefficient: -28.906110407691518
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 450.4334260089068
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: 1.7325809542475963
          powers: {beta: 6, elevator: 1}
        - coefficient: -240.01281977053873
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 52.323259472722675
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 22.579246682899416
          powers: {alpha: 1, beta: 6, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.7086497962012082
          powers: {elevator: 1}
        - coefficient: 2.6840072493099423
          powers: {beta: 5, elevator: 1}
        - coefficient: 96.18379517699097
          powers: {alpha: 2, elevator: 1}
        - coefficient: -648.0212518533708
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.6212021753793806
          powers: {beta: 2, elevator: 1}
        - coefficient: -84.55588397491503
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -30.19350322048869
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 53.459245363014
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -7.296899947005151
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.3561969468599466
          powers: {elevator: 1}
        - coefficient: 2.518224368106612
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.4193178421348245
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.3222973948126153
          powers: {beta: 6, elevator: 1}
        - coefficient: 204.00375732789433
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -15.135022444154643
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -160.55398773730738
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 32.2746456571607
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -20.585340784024364
          powers: {alpha: 2, elevator: 1}
        - coefficient: -17.90011526387956
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 151.4324669244176
          powers: {alpha: 3, elevator: 1}
        - coefficient: -30.914690245510325
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 1183.598052711155
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.19853616192380358
          powers: {beta: 1, elevator: 1}
        - coefficient: -1.3622584799294768
          powers: {beta: 3, elevator: 1}
      - - coefficient: -0.22905658221139175
          powers: {elevator: 1}
        - coefficient: 0.9825701550380067
          powers: {alpha: 1, elevator: 1}
        - coefficient: 8.95272772895375
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -4.375942012944207
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.2781782908895084
          powers: {beta: 1, elevator: 1}
        - coefficient: -3749.1451447577115
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -95.51236413154855
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1.4703046290266983
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.5971525253908725
          powers: {beta: 4, elevator: 1}
        - coefficient: 373.84448966503976
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -107.88483550317976
          powers: {alpha: 3, elevator: 1}
        - coefficient: -29.554754375876524
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 77.43645903094888
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -0.33226397924199225
          powers: {beta: 3, elevator: 1}
      - - coefficient: -3.3567702955725425
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.4858438885980625
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.033015475919113774
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.06613479819239301
          powers: {elevator: 1}
        - coefficient: -2.0528845820208117
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.5166283300013452
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.8389410199513728
          powers: {beta: 5, elevator: 1}
        - coefficient: 2109.7169369059816
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 32.800017538806195
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -11.777910957089947
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.8328902606033985
          powers: {alpha: 1, elevator: 1}
        - coefficient: 19.377862095660095
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 134.99757389294646
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.1684937610428146
          powers: {elevator: 1}
        - coefficient: 0.43807795201065947
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.1763942441119517
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.6819026467464946
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.39520600436211045
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.8971422747943185
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.4399673026154884
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 257.7119238262973
          powers: {alpha: 3, elevator: 1}
        - coefficient: 9.051998435783183
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -12.367588525594254
          powers: {alpha: 2, elevator: 1}
        - coefficient: 26.40159470895181
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -94.63364204935377
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.4934088745490991
          powers: {elevator: 1}
        - coefficient: 2.7651276494856476
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.8737486186457458
          powers: {alpha: 1, elevator: 1}
        - coefficient: 16.27518992322726
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -23.826118742845615
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2.059781287699344
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.29644298591528356
          powers: {beta: 3, elevator: 1}
        - coefficient: -5.0558582804569845
          powers: {alpha: 2, elevator: 1}
        - coefficient: -77.48262495950893
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.6743478755630633
          powers: {elevator: 1}
        - coefficient: 4.853801966268184
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.811057709269325
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.419960947914768
          powers: {alpha: 1, elevator: 1}
        - coefficient: 14.00945193272318
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -14.020530704378295
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -9.742417199653048
          powers: {alpha: 2, beta: 3, elevator: 1}
      - - coefficient: -0.8516622481365653
          powers: {elevator: 1}
        - coefficient: 5.531489353234293
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.991121605337818
          powers: {beta: 4, elevator: 1}
        - coefficient: 25.5883986775642
          powers: {alpha: 2, elevator: 1}
        - coefficient: -5.899023436551595
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.7010676827670669
          powers: {elevator: 1}
        - coefficient: 5.503175121717169
          powers: {beta: 2, elevator: 1}
        - coefficient: -5.4019352424603
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.364499943185807
          powers: {alpha: 1, elevator: 1}
        - coefficient: -5.15830782582137
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.7085976773549376
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 270.05201577818997
          powers: {alpha: 3, elevator: 1}
        - coefficient: -19.69863228141988
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -2.689834202866135
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.43852453324055884
          powers: {elevator: 1}
        - coefficient: 3.4730982670007875
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.2833033586812372
          powers: {alpha: 1, elevator: 1}
        - coefficient: -20.8796953413325
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 31.561160551590543
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 489.6277546176111
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.6552772227894789
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.9510325891241815
          powers: {alpha: 1, elevator: 1}
        - coefficient: -18.94294218613174
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 21.05609815362397
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.14576380530374725
          powers: {elevator: 1}
        - coefficient: 32.707364255955675
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -432.5780002426174
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 1.9853501870718455
          powers: {beta: 4, elevator: 1}
        - coefficient: 249.32064053027523
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -144.69968925538777
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 0.7402189311193539
          powers: {elevator: 1}
        - coefficient: 11.769684325733435
          powers: {alpha: 1, elevator: 1}
        - coefficient: 30.284825667648153
          powers: {alpha: 2, elevator: 1}
        - coefficient: -8.847638501772378
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.8754624147917051
          powers: {beta: 4, elevator: 1}
        - coefficient: 65.56376937951562
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.18137564472258078
          powers: {beta: 3, elevator: 1}
        - coefficient: -176.4511140130512
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.5246944978975896
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.100915975635179
          powers: {beta: 1, elevator: 1}
        - coefficient: -2168.841595945295
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 3983.2294092638217
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 2.9840085710374553
          powers: {elevator: 1}
        - coefficient: 15.952599543286015
          powers: {alpha: 1, elevator: 1}
        - coefficient: 309.79682975938505
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -6.210539068206204
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.3307130972866
          powers: {beta: 4, elevator: 1}
        - coefficient: -120.91085769221478
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -69.79678801042213
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 182.31087397482494
          powers: {alpha: 3, elevator: 1}
        - coefficient: 109.71886015614824
          powers: {alpha: 1, beta: 4, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -11100.827552203447
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -1.8468430351813891
          powers: {beta: 5, elevator: 1}
        - coefficient: -325.3219099612541
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 860.6006616947985
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1.8410314739666505
          powers: {beta: 4, elevator: 1}
        - coefficient: 5322.1014830734475
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.16700098009349099
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.06623346735210753
          powers: {elevator: 1}
      - - coefficient: 1006.6985768610513
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.04471667953992584
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.040252957891135144
          powers: {elevator: 1}
        - coefficient: -6.646488662764208
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.31305315793361
          powers: {beta: 2, elevator: 1}
        - coefficient: 13.057659923136823
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 12.095725078244604
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 171.5454188173287
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 6.135411155685785
          powers: {beta: 4, elevator: 1}
        - coefficient: -14.680910445728395
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -1.534833677137411
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 201.82871800038805
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -1.9599301965853984
          powers: {beta: 5, elevator: 1}
        - coefficient: -10.851629773210776
          powers: {alpha: 2, elevator: 1}
        - coefficient: -86.92161502835255
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.7045848357045874
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -6623.410601475913
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.027570569133063588
          powers: {elevator: 1}
        - coefficient: 2.6144576734276495
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -20.875578104860036
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2.6080666095731506
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.130642539174464
          powers: {beta: 1, elevator: 1}
        - coefficient: 5.423332237809521
          powers: {beta: 4, elevator: 1}
        - coefficient: 14199.507247706168
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 1.223232793068151
          powers: {alpha: 1, elevator: 1}
        - coefficient: 86.93199946219436
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.007820655247687651
          powers: {beta: 5, elevator: 1}
        - coefficient: 4.602220025039082
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -132.77810466336925
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 1281.879933615301
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -1.3091621632964419
          powers: {beta: 2, elevator: 1}
        - coefficient: -1430.1360047053747
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 1.5936099685003229
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.28106673208587746
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 6.817798931565894
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.05582466283874688
          powers: {elevator: 1}
        - coefficient: 0.8991931249032049
          powers: {beta: 5, elevator: 1}
        - coefficient: -99.64846249684605
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 21.902918551282582
          powers: {alpha: 2, elevator: 1}
        - coefficient: -4.314788226330195
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -266.9216664206059
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1247.0027027707633
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: -0.3708395435912804
          powers: {alpha: 1, elevator: 1}
        - coefficient: 632.6833343017513
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 0.006180558583890058
          powers: {elevator: 1}
        - coefficient: 0.22568482034845122
          powers: {beta: 6, elevator: 1}
        - coefficient: -81.82749238951801
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.24112722130719297
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.7955519131628661
          powers: {alpha: 1, elevator: 1}
        - coefficient: -6.887528079428008
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 332.7331738193132
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 5.385304878481846
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 26.524628970135666
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -50.8682298042341
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 34.28440241304853
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 1921.161386964935
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -4101.18629743125
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 596.6392458538993
          powers: {alpha: 3, elevator: 1}
        - coefficient: -5930.497471880077
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -81.18860271136604
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -57.11841311491878
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.3431683760286297
          powers: {beta: 5, elevator: 1}
        - coefficient: 7038.763789732534
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.19580192844404093
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.3874129603563574
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.6915513106828777
          powers: {alpha: 1, beta: 3, elevator: 1}
      - - coefficient: -0.30618472665105934
          powers: {elevator: 1}
        - coefficient: -0.25192901814233076
          powers: {alpha: 1, elevator: 1}
        - coefficient: -29.621047817980525
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2.5203404312102586
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.897213358631182
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -7.721893145621422
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 2.0147009604448756
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -5.688580774243461
          powers: {beta: 4, elevator: 1}
        - coefficient: -145.47931948900805
          powers: {alpha: 3, elevator: 1}
        - coefficient: 649.3703441119252
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 5.561623862466968
          powers: {alpha: 2, elevator: 1}
        - coefficient: -13.162155004220299
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.5354646129930298
          powers: {elevator: 1}
        - coefficient: -1.9449816205585637
          powers: {alpha: 1, elevator: 1}
        - coefficient: 12.510850477818641
          powers: {alpha: 3, elevator: 1}
        - coefficient: 2.8944436521211547
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.9277317545611228
          powers: {beta: 5, elevator: 1}
        - coefficient: 5.056038465616511
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.0034311417327473
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -5.729619396064695
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.7108453286916911
          powers: {elevator: 1}
        - coefficient: -1.269756061255367
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.07101064116756067
          powers: {alpha: 2, elevator: 1}
        - coefficient: 3.32354190242181
          powers: {beta: 2, elevator: 1}
        - coefficient: -6.051704161238713
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.4699020142160057
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.24211890014538484
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.5918377659532839
          powers: {elevator: 1}
        - coefficient: 1.8235376617636851
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.284872345358624
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.4481178166979606
          powers: {beta: 3, elevator: 1}
        - coefficient: 2.8615766959384565
          powers: {beta: 2, elevator: 1}
        - coefficient: -5.522526434998841
          powers: {beta: 4, elevator: 1}
        - coefficient: -3.8794153228219392
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -120.4486136878277
          powers: {alpha: 3, elevator: 1}
        - coefficient: 7.394542269976528
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.43271827774318783
          powers: {elevator: 1}
        - coefficient: -1.653316246307463
          powers: {beta: 5, elevator: 1}
        - coefficient: -49.86617990630681
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 3.532232092563304
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.09778735461955848
          powers: {alpha: 1, elevator: 1}
        - coefficient: -36.087366184119844
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -7.291864081581451
          powers: {beta: 4, elevator: 1}
        - coefficient: 15.54206421130524
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -13.198235722160105
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.37150151356927913
          powers: {elevator: 1}
        - coefficient: -1.3983755129726771
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.2785108170536991
          powers: {beta: 1, elevator: 1}
        - coefficient: -109.21348462234778
          powers: {alpha: 3, elevator: 1}
        - coefficient: 4.400847958114255
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.4135944437416677
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2035.5005584176708
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -13.621670452748525
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 30.37288913432471
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -30.619994095779624
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 15.307019598157474
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -9.953385947988203
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.3832991415358515
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -2.6813706028188076
          powers: {beta: 2, elevator: 1}
        - coefficient: -58.73173970530332
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.5863988832359621
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -3.9485661411031723
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.441287254434367
          powers: {beta: 5, elevator: 1}
        - coefficient: 1.6719079172421316
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.1225333145196848
          powers: {elevator: 1}
        - coefficient: 71.59020218740301
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1229.2299832237718
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -134.77966629041205
          powers: {alpha: 3, elevator: 1}
        - coefficient: 2.5121788175511295
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -253.28841589060156
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 426.30607535122425
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -12.770909756661341
          powers: {beta: 2, elevator: 1}
        - coefficient: 109.31488833472808
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.771398849215623
          powers: {beta: 3, elevator: 1}
        - coefficient: -152.87973550175477
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 14.381992028588906
          powers: {beta: 4, elevator: 1}
        - coefficient: -69.5897992839689
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -188.45288031793552
          powers: {alpha: 3, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -1.7651002615831142
          powers: {elevator: 1}
        - coefficient: 0.6974402905657635
          powers: {beta: 2, elevator: 1}
        - coefficient: 130.00961626262378
          powers: {alpha: 3, elevator: 1}
        - coefficient: -59.208090936797205
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -44.26682804762339
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 2.100760757375251
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.606222383972052
          powers: {beta: 6, elevator: 1}
      - - coefficient: -1.7302036837054229
          powers: {elevator: 1}
        - coefficient: 2.304538325165418
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.299945813157682
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.4353345876933521
          powers: {beta: 3, elevator: 1}
        - coefficient: -1.7879177383770317
          powers: {beta: 4, elevator: 1}
        - coefficient: -24.58694445394973
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 10.286296861667601
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -26.115390186734082
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -158.39010589131752
          powers: {alpha: 3, elevator: 1}
        - coefficient: -15.508920036771796
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.612241580023391
          powers: {elevator: 1}
        - coefficient: 2.7588401261401674
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.07239715186084801
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.5938410029507257
          powers: {beta: 4, elevator: 1}
        - coefficient: -8.234648780797745
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 5.15830198384201
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 23.098602131656254
          powers: {alpha: 2, elevator: 1}
        - coefficient: -15.192171281866385
          powers: {alpha: 3, elevator: 1}
        - coefficient: -21.64871537080323
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -1.3972507398780918
          powers: {elevator: 1}
        - coefficient: 3.065510444704406
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.157158548602686
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.4017637944968504
          powers: {beta: 4, elevator: 1}
        - coefficient: -583.4865775550328
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1180.7123595402165
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -55.05422028330855
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -3.7673363905449384
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -3.6870824374055187
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.4237332540871334
          powers: {beta: 5, elevator: 1}
        - coefficient: 5.14898661238391
          powers: {alpha: 2, beta: 3, elevator: 1}
      - - coefficient: -1.102146870985348
          powers: {elevator: 1}
        - coefficient: 1.9326455532920666
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.870290330659225
          powers: {alpha: 1, elevator: 1}
        - coefficient: -19.501128632505196
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 29.374593832105262
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 4.855761244806479
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 44.151380372162876
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.3605778486165657
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.10388453287930685
          powers: {beta: 3, elevator: 1}
        - coefficient: -276.8839610638165
          powers: {alpha: 3, elevator: 1}
        - coefficient: 2569.550531271772
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -3827.846393503524
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -25.60863995440506
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: 1967.6310116823458
          powers: {alpha: 3, beta: 5, elevator: 1}
        - coefficient: 43.99159386987915
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 0.6288345812749926
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -154.2812374622079
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 25.354826911132324
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 143.573425025819
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -1286.1516460947062
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -5.091176800720958
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.05699337296169695
          powers: {beta: 5, elevator: 1}
      - - coefficient: -0.7244852372878064
          powers: {elevator: 1}
        - coefficient: 0.5196609727808722
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.8181914054171312
          powers: {alpha: 1, elevator: 1}
        - coefficient: 15.009315502657746
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.4950053828086306
          powers: {beta: 5, elevator: 1}
        - coefficient: 3.7684471194946396
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 1.4776212887272175
          powers: {beta: 4, elevator: 1}
        - coefficient: -7.154460318875805
          powers: {alpha: 2, elevator: 1}
        - coefficient: 49.212646140259345
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.45379293588259634
          powers: {elevator: 1}
        - coefficient: 1.6750302921107474
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.2941011303011163
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.0057844157570448
          powers: {beta: 5, elevator: 1}
        - coefficient: -3.6301658343918
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.6951005750602615
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -0.36121425627161335
          powers: {elevator: 1}
        - coefficient: 1.1934660126956786
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.2100882472013221
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.4216007016001587
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.14056339359918293
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.34311549235783567
          powers: {elevator: 1}
        - coefficient: 1.3494733752405126
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.49144542734467006
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.3173071120379095
          powers: {elevator: 1}
        - coefficient: 1.5577240049900725
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.3332361767388669
          powers: {beta: 2, elevator: 1}
      - - coefficient: -0.3582226908727705
          powers: {elevator: 1}
        - coefficient: 1.5823547481977558
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.9642327817340398
          powers: {beta: 2, elevator: 1}
        - coefficient: -26.016188284390793
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.5612997436494737
          powers: {beta: 4, elevator: 1}
        - coefficient: 22.482398133908866
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -35.31924603925826
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -1.4411908207591198
          powers: {alpha: 1, elevator: 1}
        - coefficient: -14.944661287695002
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: 1.9692034278976915
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.774063916210619
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.2954018898243843
          powers: {elevator: 1}
        - coefficient: 2.484075206810341
          powers: {beta: 2, elevator: 1}
        - coefficient: 29.48048468672199
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.7631404402849484
          powers: {beta: 4, elevator: 1}
        - coefficient: -8.675910223864067
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -62.60441333562737
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -33.739307375119346
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.7765415107994206
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.32335059683120143
          powers: {elevator: 1}
        - coefficient: 4.075712443066129
          powers: {alpha: 1, elevator: 1}
        - coefficient: -7.411260868443206
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1837.3226492782876
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -3.264451880708304
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.265732792411565
          powers: {beta: 2, elevator: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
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
      - - coefficient: 1.0499177871027499
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.25046923581310615
          powers: {beta: 5, aileron: 1}
      - - coefficient: -0.34349954166559293
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.9971324576753523
          powers: {beta: 3, aileron: 1}
      - - coefficient: -490.24637617755826
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -422.5548750019967
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -1.0922207028857869
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.7862850157060137
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.1998163011894576
          powers: {beta: 3, aileron: 1}
        - coefficient: -3.1744277426567455
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -3.5174596108541887
          powers: {beta: 1, aileron: 1}
        - coefficient: 5.297455544425224
          powers: {beta: 3, aileron: 1}
        - coefficient: -12.639990216873539
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 38.531833252618554
          powers: {alpha: 1, beta: 5, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.22307326598245894
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.3258911468821342
          powers: {aileron: 1}
        - coefficient: 8.428387064156848
          powers: {beta: 4, aileron: 1}
        - coefficient: -1462.0306344430824
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -46.054505929664806
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 3.448945475423249
          powers: {beta: 2, aileron: 1}
        - coefficient: 683.2580187520289
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -70.02033506491068
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 129.37607144890373
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.2797891763197636
          powers: {aileron: 1}
        - coefficient: 4.01709002228832
          powers: {beta: 4, aileron: 1}
        - coefficient: 159.82934355501823
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 3861.2560818091233
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -1.087353253531563
          powers: {beta: 2, aileron: 1}
        - coefficient: -746.6675176623785
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -92.58482384463034
          powers: {alpha: 3, aileron: 1}
        - coefficient: -12.623649328173752
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.15075511086236898
          powers: {aileron: 1}
        - coefficient: -6201.10734273419
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -2.0222743741573725
          powers: {beta: 2, aileron: 1}
        - coefficient: 3.0503865105100343
          powers: {beta: 4, aileron: 1}
        - coefficient: 2.2789248407485663
          powers: {alpha: 1, aileron: 1}
        - coefficient: -9.444353394995977
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 73.41715962379664
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 4.457338262679017
          powers: {alpha: 2, aileron: 1}
        - coefficient: -290.26182978981205
          powers: {alpha: 3, aileron: 1}
        - coefficient: -34.120561500900536
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.1731181498903059
          powers: {aileron: 1}
        - coefficient: 16.093185549844968
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 4.138450451373
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.0058572898680502
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.182951639013953
          powers: {alpha: 1, aileron: 1}
        - coefficient: 188.6325090180387
          powers: {alpha: 3, aileron: 1}
        - coefficient: 904.5068295717307
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -32.088287880269284
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 7.7344426183061445
          powers: {alpha: 2, aileron: 1}
        - coefficient: -36.529822939329264
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.26915061226245174
          powers: {aileron: 1}
        - coefficient: -38.419211052142714
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.7497273082252912
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.9177917842807828
          powers: {beta: 4, aileron: 1}
        - coefficient: -187.85799676672053
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -18.510467195196718
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 3.53146315850992
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -23.082175485439166
          powers: {alpha: 2, aileron: 1}
        - coefficient: 129.06356494094808
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.3067692972858921
          powers: {aileron: 1}
        - coefficient: -402.1157607365098
          powers: {alpha: 3, aileron: 1}
        - coefficient: 3.3712602248505106
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.21640154060580585
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.7678747650888869
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.2293501586994542
          powers: {beta: 2, aileron: 1}
        - coefficient: 2723.8821623784465
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -4868.14916379473
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 3.9298831977272255
          powers: {beta: 4, aileron: 1}
        - coefficient: -3.122857247409103
          powers: {beta: 6, aileron: 1}
      - - coefficient: -0.43002774898174173
          powers: {aileron: 1}
        - coefficient: -9.256770519085359
          powers: {alpha: 1, aileron: 1}
        - coefficient: -32.7755442559037
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.5477148935150815
          powers: {beta: 2, aileron: 1}
        - coefficient: 84.29518337989717
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -162.82286500788248
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -2.7020598697512903
          powers: {beta: 4, aileron: 1}
        - coefficient: 288.49001803148843
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -401.0984600403025
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 48.288488660398805
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: -0.9938076470489722
          powers: {aileron: 1}
        - coefficient: -2.424713075105098
          powers: {alpha: 1, aileron: 1}
        - coefficient: 6.005560196370459
          powers: {beta: 2, aileron: 1}
        - coefficient: -10.310988388911065
          powers: {beta: 4, aileron: 1}
        - coefficient: 29.02199606518433
          powers: {alpha: 2, aileron: 1}
        - coefficient: 20.330807363844574
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -293.41334063771785
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 17.377240567763998
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -38.70848174601964
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.9275676236509004
          powers: {aileron: 1}
        - coefficient: -6.761372437286159
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 5.3101594176978395
          powers: {beta: 2, aileron: 1}
        - coefficient: 6023.155060507772
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 1.297438265900613
          powers: {alpha: 1, aileron: 1}
        - coefficient: 361.8622930214513
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -10.749640750243945
          powers: {beta: 4, aileron: 1}
        - coefficient: 1227.051903697597
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -274.06329586225314
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.7981590534951749
          powers: {aileron: 1}
        - coefficient: -61.65591460233125
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -270.5272800705551
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 155.4027457696613
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -10.500717415415393
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.14561820744341225
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.4510011851362503
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3648.242888983754
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 201.0204426247863
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.8380514319966254
          powers: {aileron: 1}
        - coefficient: -7510.416532664448
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 10.345905579005896
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -8.896573040972996
          powers: {beta: 2, aileron: 1}
        - coefficient: -744.996286182111
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -2.6810860715450198
          powers: {alpha: 1, aileron: 1}
        - coefficient: 24.426965103981722
          powers: {beta: 4, aileron: 1}
      - - coefficient: -1.1295583604601245
          powers: {aileron: 1}
        - coefficient: 79.34889430256855
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 22.14806848760745
          powers: {beta: 4, aileron: 1}
        - coefficient: 271.97629406178123
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -88.7894561278655
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -324.4207999749127
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 9.211339013760455
          powers: {beta: 4, aileron: 1}
        - coefficient: -1.301451757523109
          powers: {aileron: 1}
        - coefficient: -123.64963815712628
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 11.922227237273667
          powers: {beta: 2, aileron: 1}
        - coefficient: 104.15999653223432
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -5.464603157542948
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
      name: Cm_aileron+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.22307326598245894
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.3258911468821342
          powers: {aileron: 1}
        - coefficient: -8.428387064156848
          powers: {beta: 4, aileron: 1}
        - coefficient: 1462.0306344430824
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 46.054505929664806
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.448945475423249
          powers: {beta: 2, aileron: 1}
        - coefficient: -683.2580187520289
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 70.02033506491068
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -129.37607144890373
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.2797891763197636
          powers: {aileron: 1}
        - coefficient: -4.01709002228832
          powers: {beta: 4, aileron: 1}
        - coefficient: -159.82934355501823
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -3861.2560818091233
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 1.087353253531563
          powers: {beta: 2, aileron: 1}
        - coefficient: 746.6675176623785
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 92.58482384463034
          powers: {alpha: 3, aileron: 1}
        - coefficient: 12.623649328173752
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.15075511086236898
          powers: {aileron: 1}
        - coefficient: 6201.10734273419
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 2.0222743741573725
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.0503865105100343
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.2789248407485663
          powers: {alpha: 1, aileron: 1}
        - coefficient: 9.444353394995977
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -73.41715962379664
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -4.457338262679017
          powers: {alpha: 2, aileron: 1}
        - coefficient: 290.26182978981205
          powers: {alpha: 3, aileron: 1}
        - coefficient: 34.120561500900536
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.1731181498903059
          powers: {aileron: 1}
        - coefficient: -16.093185549844968
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -4.138450451373
          powers: {beta: 4, aileron: 1}
        - coefficient: 2.0058572898680502
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.182951639013953
          powers: {alpha: 1, aileron: 1}
        - coefficient: -188.6325090180387
          powers: {alpha: 3, aileron: 1}
        - coefficient: -904.5068295717307
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 32.088287880269284
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -7.7344426183061445
          powers: {alpha: 2, aileron: 1}
        - coefficient: 36.529822939329264
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.26915061226245174
          powers: {aileron: 1}
        - coefficient: 38.419211052142714
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.7497273082252912
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.9177917842807828
          powers: {beta: 4, aileron: 1}
        - coefficient: 187.85799676672053
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 18.510467195196718
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -3.53146315850992
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 23.082175485439166
          powers: {alpha: 2, aileron: 1}
        - coefficient: -129.06356494094808
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.3067692972858921
          powers: {aileron: 1}
        - coefficient: 402.1157607365098
          powers: {alpha: 3, aileron: 1}
        - coefficient: -3.3712602248505106
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.21640154060580585
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.7678747650888869
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.2293501586994542
          powers: {beta: 2, aileron: 1}
        - coefficient: -2723.8821623784465
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 4868.14916379473
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -3.9298831977272255
          powers: {beta: 4, aileron: 1}
        - coefficient: 3.122857247409103
          powers: {beta: 6, aileron: 1}
      - - coefficient: 0.43002774898174173
          powers: {aileron: 1}
        - coefficient: 9.256770519085359
          powers: {alpha: 1, aileron: 1}
        - coefficient: 32.7755442559037
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.5477148935150815
          powers: {beta: 2, aileron: 1}
        - coefficient: -84.29518337989717
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 162.82286500788248
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 2.7020598697512903
          powers: {beta: 4, aileron: 1}
        - coefficient: -288.49001803148843
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 401.0984600403025
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -48.288488660398805
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: 0.9938076470489722
          powers: {aileron: 1}
        - coefficient: 2.424713075105098
          powers: {alpha: 1, aileron: 1}
        - coefficient: -6.005560196370459
          powers: {beta: 2, aileron: 1}
        - coefficient: 10.310988388911065
          powers: {beta: 4, aileron: 1}
        - coefficient: -29.02199606518433
          powers: {alpha: 2, aileron: 1}
        - coefficient: -20.330807363844574
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 293.41334063771785
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -17.377240567763998
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 38.70848174601964
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.9275676236509004
          powers: {aileron: 1}
        - coefficient: 6.761372437286159
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -5.3101594176978395
          powers: {beta: 2, aileron: 1}
        - coefficient: -6023.155060507772
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -1.297438265900613
          powers: {alpha: 1, aileron: 1}
        - coefficient: -361.8622930214513
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 10.749640750243945
          powers: {beta: 4, aileron: 1}
        - coefficient: -1227.051903697597
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 274.06329586225314
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.7981590534951749
          powers: {aileron: 1}
        - coefficient: 61.65591460233125
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 270.5272800705551
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -155.4027457696613
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 10.500717415415393
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.14561820744341225
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.4510011851362503
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3648.242888983754
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -201.0204426247863
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 0.8380514319966254
          powers: {aileron: 1}
        - coefficient: 7510.416532664448
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -10.345905579005896
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 8.896573040972996
          powers: {beta: 2, aileron: 1}
        - coefficient: 744.996286182111
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 2.6810860715450198
          powers: {alpha: 1, aileron: 1}
        - coefficient: -24.426965103981722
          powers: {beta: 4, aileron: 1}
      - - coefficient: 1.1295583604601245
          powers: {aileron: 1}
        - coefficient: -79.34889430256855
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -22.14806848760745
          powers: {beta: 4, aileron: 1}
        - coefficient: -271.97629406178123
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 88.7894561278655
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 324.4207999749127
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -9.211339013760455
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.301451757523109
          powers: {aileron: 1}
        - coefficient: 123.64963815712628
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -11.922227237273667
          powers: {beta: 2, aileron: 1}
        - coefficient: -104.15999653223432
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 5.464603157542948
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
      name: Cm_aileron+-20sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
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
      - - coefficient: 0.3714618197589115
          powers: {alpha: 1, beta: 1, aileron: 1}
      - []
      - - coefficient: -0.27618456974743105
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.09299603302451118
          powers: {beta: 5, aileron: 1}
      - - coefficient: -0.31022965320984874
          powers: {beta: 5, aileron: 1}
      - - coefficient: 1284.5792264325928
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -138.31561690915316
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 1.1536430179582844
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.721644974800683
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -2.1492819626690194
          powers: {beta: 3, aileron: 1}
      - - coefficient: 2.7738060554199735
          powers: {beta: 1, aileron: 1}
        - coefficient: -4.0995101906963995
          powers: {beta: 3, aileron: 1}
        - coefficient: 10.76404300567458
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -27.981776310458017
          powers: {alpha: 1, beta: 5, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 371.0230804015787
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -2.9894660650927474
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.3173522291483628
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.1167762505814042
          powers: {aileron: 1}
        - coefficient: 49.68380947942976
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -7.227497898472587
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 14.694149129184266
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.07879790219822132
          powers: {aileron: 1}
        - coefficient: 253.04731636718245
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.891846484866882
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.4878059262784338
          powers: {alpha: 1, aileron: 1}
        - coefficient: -70.30367438741717
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.6990874716662107
          powers: {beta: 2, aileron: 1}
        - coefficient: -949.1734949734837
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.7469225959203815
          powers: {beta: 2, aileron: 1}
        - coefficient: -61.68215257605965
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -2802.9028219330326
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 105.77119300798594
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.1154466690647986
          powers: {alpha: 1, aileron: 1}
        - coefficient: -165.41274858818787
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 8.710506474171309
          powers: {alpha: 2, aileron: 1}
        - coefficient: 469.0182424614575
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 16.435858334233185
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.05596179836089494
          powers: {aileron: 1}
        - coefficient: 0.5410609964743942
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.482159864469453
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1100.231298192663
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -20.202036219424016
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.1995684316591562
          powers: {beta: 4, aileron: 1}
        - coefficient: 269.0821806148291
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.2258216143636461
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.10470661119297815
          powers: {aileron: 1}
        - coefficient: -11.51937666912077
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.8355371582383514
          powers: {alpha: 1, aileron: 1}
        - coefficient: 5.162443282460618
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -20.286453824613748
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.16537380169789276
          powers: {beta: 4, aileron: 1}
        - coefficient: 353.45009457722557
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 1.6441193402119985
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.8008564640395898
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.1873320823583655
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.05606154256833863
          powers: {aileron: 1}
        - coefficient: 104.7823512019301
          powers: {alpha: 3, aileron: 1}
        - coefficient: -60.2488709834554
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 6.995248020492954
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -3.517878748927418
          powers: {beta: 4, aileron: 1}
        - coefficient: 19.729842464822127
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.2201139033482447
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 1.3880870823947424
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.1356323925162489
          powers: {aileron: 1}
        - coefficient: 0.9430276060915896
          powers: {alpha: 2, aileron: 1}
        - coefficient: 3.0435684510282006
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.4935993200968698
          powers: {beta: 2, aileron: 1}
        - coefficient: 360.7222006767398
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -29.212317615369827
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 48.42262184952467
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -89.55719949337865
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 296.83334734578665
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 82.93274191762005
          powers: {alpha: 3, aileron: 1}
        - coefficient: -2.160967952324579
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.3917982095756052
          powers: {beta: 2, aileron: 1}
        - coefficient: 3.99872951761196
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.03559188068136037
          powers: {aileron: 1}
        - coefficient: -0.5588485226474225
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 13.150215211966694
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 3.7825397651368213
          powers: {beta: 4, aileron: 1}
        - coefficient: -1.1911397026134083
          powers: {beta: 2, aileron: 1}
        - coefficient: 14455.512526200235
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -1811.156095128503
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 743.3065075035438
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -34041.01100434677
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -49.84180264456537
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.02807145194519767
          powers: {aileron: 1}
      - - coefficient: 6.69878806237427
          powers: {alpha: 2, aileron: 1}
        - coefficient: 71.89566774074251
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -793.7181475134345
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -180.91154691794463
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1673.187757963258
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.025146059074529277
          powers: {aileron: 1}
        - coefficient: -6.378686330045302
          powers: {beta: 4, aileron: 1}
        - coefficient: 3.2008530192157028
          powers: {beta: 2, aileron: 1}
        - coefficient: -726.234400754027
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -94.11545804048615
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 10.755352731014193
          powers: {beta: 2, aileron: 1}
        - coefficient: -405.58178882826775
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -28.57756292986611
          powers: {beta: 4, aileron: 1}
        - coefficient: 935.0228209561657
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 2.136932880552776
          powers: {alpha: 1, aileron: 1}
        - coefficient: 4291.41084380853
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.010877375304079107
          powers: {aileron: 1}
      - - coefficient: -25.554771258243044
          powers: {beta: 4, aileron: 1}
        - coefficient: -95.97628615935034
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.2565473716126791
          powers: {aileron: 1}
        - coefficient: 122.30737758800102
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 17.423689280413207
          powers: {alpha: 3, aileron: 1}
        - coefficient: -255.72624232467945
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 1.791916356257553
          powers: {beta: 2, aileron: 1}
      - - coefficient: -11.519933682646421
          powers: {beta: 4, aileron: 1}
        - coefficient: 1038.9279838913014
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.8572185837596513
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.45054891965868465
          powers: {aileron: 1}
        - coefficient: 13838.099955934658
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -10.468317925227922
          powers: {beta: 2, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -371.0230804015787
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 2.9894660650927474
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.3173522291483628
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.1167762505814042
          powers: {aileron: 1}
        - coefficient: -49.68380947942976
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 7.227497898472587
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -14.694149129184266
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.07879790219822132
          powers: {aileron: 1}
        - coefficient: -253.04731636718245
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.891846484866882
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.4878059262784338
          powers: {alpha: 1, aileron: 1}
        - coefficient: 70.30367438741717
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.6990874716662107
          powers: {beta: 2, aileron: 1}
        - coefficient: 949.1734949734837
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.7469225959203815
          powers: {beta: 2, aileron: 1}
        - coefficient: 61.68215257605965
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 2802.9028219330326
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -105.77119300798594
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.1154466690647986
          powers: {alpha: 1, aileron: 1}
        - coefficient: 165.41274858818787
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -8.710506474171309
          powers: {alpha: 2, aileron: 1}
        - coefficient: -469.0182424614575
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -16.435858334233185
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.05596179836089494
          powers: {aileron: 1}
        - coefficient: -0.5410609964743942
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.482159864469453
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1100.231298192663
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 20.202036219424016
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.1995684316591562
          powers: {beta: 4, aileron: 1}
        - coefficient: -269.0821806148291
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.2258216143636461
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.10470661119297815
          powers: {aileron: 1}
        - coefficient: 11.51937666912077
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.8355371582383514
          powers: {alpha: 1, aileron: 1}
        - coefficient: -5.162443282460618
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 20.286453824613748
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.16537380169789276
          powers: {beta: 4, aileron: 1}
        - coefficient: -353.45009457722557
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -1.6441193402119985
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.8008564640395898
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3.1873320823583655
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.05606154256833863
          powers: {aileron: 1}
        - coefficient: -104.7823512019301
          powers: {alpha: 3, aileron: 1}
        - coefficient: 60.2488709834554
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -6.995248020492954
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 3.517878748927418
          powers: {beta: 4, aileron: 1}
        - coefficient: -19.729842464822127
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.2201139033482447
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -1.3880870823947424
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.1356323925162489
          powers: {aileron: 1}
        - coefficient: -0.9430276060915896
          powers: {alpha: 2, aileron: 1}
        - coefficient: -3.0435684510282006
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.4935993200968698
          powers: {beta: 2, aileron: 1}
        - coefficient: -360.7222006767398
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 29.212317615369827
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -48.42262184952467
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 89.55719949337865
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -296.83334734578665
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -82.93274191762005
          powers: {alpha: 3, aileron: 1}
        - coefficient: 2.160967952324579
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.3917982095756052
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.99872951761196
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.03559188068136037
          powers: {aileron: 1}
        - coefficient: 0.5588485226474225
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -13.150215211966694
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -3.7825397651368213
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.1911397026134083
          powers: {beta: 2, aileron: 1}
        - coefficient: -14455.512526200235
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 1811.156095128503
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -743.3065075035438
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 34041.01100434677
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 49.84180264456537
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.02807145194519767
          powers: {aileron: 1}
      - - coefficient: -6.69878806237427
          powers: {alpha: 2, aileron: 1}
        - coefficient: -71.89566774074251
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 793.7181475134345
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 180.91154691794463
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1673.187757963258
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.025146059074529277
          powers: {aileron: 1}
        - coefficient: 6.378686330045302
          powers: {beta: 4, aileron: 1}
        - coefficient: -3.2008530192157028
          powers: {beta: 2, aileron: 1}
        - coefficient: 726.234400754027
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 94.11545804048615
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -10.755352731014193
          powers: {beta: 2, aileron: 1}
        - coefficient: 405.58178882826775
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 28.57756292986611
          powers: {beta: 4, aileron: 1}
        - coefficient: -935.0228209561657
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -2.136932880552776
          powers: {alpha: 1, aileron: 1}
        - coefficient: -4291.41084380853
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.010877375304079107
          powers: {aileron: 1}
      - - coefficient: 25.554771258243044
          powers: {beta: 4, aileron: 1}
        - coefficient: 95.97628615935034
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.2565473716126791
          powers: {aileron: 1}
        - coefficient: -122.30737758800102
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -17.423689280413207
          powers: {alpha: 3, aileron: 1}
        - coefficient: 255.72624232467945
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -1.791916356257553
          powers: {beta: 2, aileron: 1}
      - - coefficient: 11.519933682646421
          powers: {beta: 4, aileron: 1}
        - coefficient: -1038.9279838913014
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.8572185837596513
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.45054891965868465
          powers: {aileron: 1}
        - coefficient: -13838.099955934658
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 10.468317925227922
          powers: {beta: 2, aileron: 1}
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
      name: Cm_rudder+-10sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 6736.360000301442
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -3287.3970808447975
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 3.1419589910994197
          powers: {beta: 5, rudder: 1}
        - coefficient: -1.4633089888967727
          powers: {beta: 3, rudder: 1}
      - - coefficient: -20.03808798510696
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 892.0499276154903
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -0.028400396519878076
          powers: {beta: 1, rudder: 1}
        - coefficient: 5.411590102807597
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.8829042863787501
          powers: {beta: 5, rudder: 1}
        - coefficient: -91.68161471090872
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -0.6420161767732188
          powers: {beta: 5, rudder: 1}
      - - coefficient: 1.722458429851237
          powers: {alpha: 1, beta: 5, rudder: 1}
      - []
      - - coefficient: -0.3773239605261093
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.8906888730219771
          powers: {beta: 5, rudder: 1}
      - - coefficient: -94.14393217704483
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -4.148663406061928
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.5301806305571295
          powers: {beta: 3, rudder: 1}
      - - coefficient: 6943.177395065604
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -5030.973901687789
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -0.5307253616629212
          powers: {beta: 5, rudder: 1}
      - - coefficient: 123.6369451295516
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1634.4777278111733
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -298.83208753163603
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -48.16550489564151
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 273.68783275620916
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 876.4316565705338
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -1.5241789332303612
          powers: {beta: 1, rudder: 1}
        - coefficient: -41.539796784211426
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -7.4899445757723075
          powers: {beta: 3, rudder: 1}
        - coefficient: 16.017742508500692
          powers: {beta: 5, rudder: 1}
        - coefficient: -98.63876027097838
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -31.397109049362903
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 120.60685042903832
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -578.0824004560601
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -10.670753837994152
          powers: {beta: 1, rudder: 1}
        - coefficient: -80.27391360382036
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 50.280317627587806
          powers: {beta: 5, rudder: 1}
        - coefficient: 835.3756566106554
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -97.96698619135415
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 184.25235733868342
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -17.945573798686734
          powers: {beta: 3, rudder: 1}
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
      name: Cm_rudder+-10pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.1656391196533297
          powers: {rudder: 1}
        - coefficient: 6.761326977810755
          powers: {beta: 6, rudder: 1}
        - coefficient: -115.36468767645162
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 124.1258260830223
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: -0.6876807653644884
          powers: {beta: 2, rudder: 1}
        - coefficient: 52.63246423600162
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -24.42450485318342
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: -0.1453405830697217
          powers: {rudder: 1}
        - coefficient: 1.2947868749631588
          powers: {beta: 6, rudder: 1}
        - coefficient: -148.71987440638352
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 672.9883563876114
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 3118.669966528618
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 3.8536162138486785
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.17150298113325743
          powers: {rudder: 1}
        - coefficient: 3.084081358910867
          powers: {beta: 6, rudder: 1}
        - coefficient: -20.071761127605004
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -653.8724438730234
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 1577.9819462617263
          powers: {alpha: 3, beta: 6, rudder: 1}
      - - coefficient: -0.1031304216795753
          powers: {rudder: 1}
        - coefficient: -5.4672679086719365
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -52.94156834093745
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 0.07787180693048253
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.08142645548336055
          powers: {rudder: 1}
        - coefficient: 1.4025311577121866
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -125.17291476614787
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -0.19940812846123343
          powers: {rudder: 1}
        - coefficient: 0.5269405066251344
          powers: {beta: 2, rudder: 1}
        - coefficient: -2.0837396351577966
          powers: {alpha: 1, rudder: 1}
        - coefficient: 5.936785482056642
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.3911372490119731
          powers: {rudder: 1}
        - coefficient: 0.9753611654975132
          powers: {beta: 2, rudder: 1}
        - coefficient: -167.14024901444492
          powers: {alpha: 3, rudder: 1}
        - coefficient: 460.46982687820076
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -0.40226600492674974
          powers: {rudder: 1}
        - coefficient: 0.9888639936534934
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.5320037520951358
          powers: {alpha: 1, beta: 6, rudder: 1}
      - - coefficient: -0.3605702000814768
          powers: {rudder: 1}
        - coefficient: 1.2487749372536048
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.2060677829343434
          powers: {beta: 4, rudder: 1}
        - coefficient: 3.6673955681435366
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -316.9659830710305
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -13.860895991853567
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: -0.36473092396243867
          powers: {rudder: 1}
        - coefficient: -70.35757846324941
          powers: {alpha: 2, rudder: 1}
        - coefficient: 2668.7820093431656
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 3.298917740780355
          powers: {beta: 2, rudder: 1}
        - coefficient: 167.64004570263103
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 18.879726712449223
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -7.275279923049676
          powers: {beta: 4, rudder: 1}
        - coefficient: -66.7226840036876
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -1.5346692769604349
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1002.7288297124916
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -0.3554705022324562
          powers: {rudder: 1}
        - coefficient: -71.64586309267743
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 4.820778616068682
          powers: {beta: 2, rudder: 1}
        - coefficient: -15.005398285983295
          powers: {beta: 4, rudder: 1}
        - coefficient: 301.56819294329523
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -756.8749273753817
          powers: {alpha: 3, rudder: 1}
        - coefficient: -98.81306511884713
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 48.39662172465551
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 434.55543495630644
          powers: {alpha: 3, rudder: 1}
        - coefficient: 484.2033280418353
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -0.6684303340756231
          powers: {rudder: 1}
        - coefficient: 68.7384330213064
          powers: {alpha: 2, rudder: 1}
        - coefficient: 9.604035143182431
          powers: {beta: 2, rudder: 1}
        - coefficient: -25.959249376475825
          powers: {beta: 4, rudder: 1}
      - - coefficient: 34.62952366796505
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 13.887520342881924
          powers: {beta: 2, rudder: 1}
        - coefficient: 12.683553869546005
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.7256023409214365
          powers: {rudder: 1}
        - coefficient: -105.06161915765975
          powers: {alpha: 2, rudder: 1}
        - coefficient: -32.20101689366563
          powers: {beta: 4, rudder: 1}
        - coefficient: -36.27575596879517
          powers: {alpha: 1, beta: 4, rudder: 1}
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
      name: Cm_rudder+-10neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.1656391196533297
          powers: {rudder: 1}
        - coefficient: -6.761326977810755
          powers: {beta: 6, rudder: 1}
        - coefficient: 115.36468767645162
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -124.1258260830223
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 0.6876807653644884
          powers: {beta: 2, rudder: 1}
        - coefficient: -52.63246423600162
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 24.42450485318342
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: 0.1453405830697217
          powers: {rudder: 1}
        - coefficient: -1.2947868749631588
          powers: {beta: 6, rudder: 1}
        - coefficient: 148.71987440638352
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -672.9883563876114
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -3118.669966528618
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: -3.8536162138486785
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.17150298113325743
          powers: {rudder: 1}
        - coefficient: -3.084081358910867
          powers: {beta: 6, rudder: 1}
        - coefficient: 20.071761127605004
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 653.8724438730234
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -1577.9819462617263
          powers: {alpha: 3, beta: 6, rudder: 1}
      - - coefficient: 0.1031304216795753
          powers: {rudder: 1}
        - coefficient: 5.4672679086719365
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 52.94156834093745
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -0.07787180693048253
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.08142645548336055
          powers: {rudder: 1}
        - coefficient: -1.4025311577121866
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 125.17291476614787
          powers: {alpha: 3, rudder: 1}
      - - coefficient: 0.19940812846123343
          powers: {rudder: 1}
        - coefficient: -0.5269405066251344
          powers: {beta: 2, rudder: 1}
        - coefficient: 2.0837396351577966
          powers: {alpha: 1, rudder: 1}
        - coefficient: -5.936785482056642
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.3911372490119731
          powers: {rudder: 1}
        - coefficient: -0.9753611654975132
          powers: {beta: 2, rudder: 1}
        - coefficient: 167.14024901444492
          powers: {alpha: 3, rudder: 1}
        - coefficient: -460.46982687820076
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 0.40226600492674974
          powers: {rudder: 1}
        - coefficient: -0.9888639936534934
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.5320037520951358
          powers: {alpha: 1, beta: 6, rudder: 1}
      - - coefficient: 0.3605702000814768
          powers: {rudder: 1}
        - coefficient: -1.2487749372536048
          powers: {beta: 2, rudder: 1}
        - coefficient: 1.2060677829343434
          powers: {beta: 4, rudder: 1}
        - coefficient: -3.6673955681435366
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 316.9659830710305
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 13.860895991853567
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: 0.36473092396243867
          powers: {rudder: 1}
        - coefficient: 70.35757846324941
          powers: {alpha: 2, rudder: 1}
        - coefficient: -2668.7820093431656
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -3.298917740780355
          powers: {beta: 2, rudder: 1}
        - coefficient: -167.64004570263103
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -18.879726712449223
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 7.275279923049676
          powers: {beta: 4, rudder: 1}
        - coefficient: 66.7226840036876
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 1.5346692769604349
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1002.7288297124916
          powers: {alpha: 3, rudder: 1}
      - - coefficient: 0.3554705022324562
          powers: {rudder: 1}
        - coefficient: 71.64586309267743
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -4.820778616068682
          powers: {beta: 2, rudder: 1}
        - coefficient: 15.005398285983295
          powers: {beta: 4, rudder: 1}
        - coefficient: -301.56819294329523
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 756.8749273753817
          powers: {alpha: 3, rudder: 1}
        - coefficient: 98.81306511884713
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -48.39662172465551
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -434.55543495630644
          powers: {alpha: 3, rudder: 1}
        - coefficient: -484.2033280418353
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 0.6684303340756231
          powers: {rudder: 1}
        - coefficient: -68.7384330213064
          powers: {alpha: 2, rudder: 1}
        - coefficient: -9.604035143182431
          powers: {beta: 2, rudder: 1}
        - coefficient: 25.959249376475825
          powers: {beta: 4, rudder: 1}
      - - coefficient: -34.62952366796505
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -13.887520342881924
          powers: {beta: 2, rudder: 1}
        - coefficient: -12.683553869546005
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.7256023409214365
          powers: {rudder: 1}
        - coefficient: 105.06161915765975
          powers: {alpha: 2, rudder: 1}
        - coefficient: 32.20101689366563
          powers: {beta: 4, rudder: 1}
        - coefficient: 36.27575596879517
          powers: {alpha: 1, beta: 4, rudder: 1}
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
      name: Cm_rudder+-30sat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.9999295359585948
          powers: {beta: 3, rudder: 1}
        - coefficient: 21.404490338906605
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.23074718524365984
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.6673437919329834
          powers: {beta: 5, rudder: 1}
        - coefficient: -43.02683514964896
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 41.31332434284318
          powers: {alpha: 2, beta: 5, rudder: 1}
      - - coefficient: -0.3408701516084993
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.11812737064064756
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.3923714906619753
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.1927780749542197
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 1.8361390525133199
          powers: {beta: 5, rudder: 1}
        - coefficient: 2.9932640948622224
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -10.321108337993321
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 10.258869450671009
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 0.2499651766041572
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.7342188355803612
          powers: {beta: 3, rudder: 1}
      - - coefficient: 2.1505064544153236
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.5712200675355571
          powers: {beta: 1, rudder: 1}
        - coefficient: -2.3852007098463224
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.489422705560231
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -11.140541510162402
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: 0.7848999150026965
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.37667339345699236
          powers: {beta: 1, rudder: 1}
        - coefficient: -1.3172918103647262
          powers: {beta: 3, rudder: 1}
        - coefficient: -3.5697375047400093
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 13.336853266539057
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -12.669823486757553
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -53.079377798759715
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 0.15108250972788154
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.4781974330276813
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.24338182713816123
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.16115873870535574
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.5692362015471589
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.4479600973072355
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.13186093707462648
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.07058599199218933
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.11776492730225699
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 583.9466830338878
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -0.09607440265747201
          powers: {beta: 1, rudder: 1}
        - coefficient: -9.317478261654717
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -365.29796561625034
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -0.31142665466807823
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 17.02481548595907
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 0.7956142171537924
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 7.9825168855395345
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 3867.0272406240765
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -2609.156903739958
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -635.5802826929004
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -3.148477080100523
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.9879206266327896
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.2459452086958328
          powers: {beta: 1, rudder: 1}
      - - coefficient: -1.4138261823358171
          powers: {beta: 1, rudder: 1}
        - coefficient: -7.5842520236700945
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -1224.0124584414916
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -14.325222930395565
          powers: {beta: 5, rudder: 1}
        - coefficient: 9.720571817560517
          powers: {beta: 3, rudder: 1}
        - coefficient: 1670.8867262814015
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: -3.6006386860650843
          powers: {beta: 1, rudder: 1}
        - coefficient: -42.68988637855362
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -28.233807578718846
          powers: {beta: 5, rudder: 1}
        - coefficient: 19.72884426731014
          powers: {beta: 3, rudder: 1}
        - coefficient: -8.122814917375802
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -38.86676047568725
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 29.451344558960606
          powers: {alpha: 1, beta: 3, rudder: 1}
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
      name: Cm_rudder+-30pos
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.14722505909579353
          powers: {rudder: 1}
        - coefficient: -4.876415511853355
          powers: {alpha: 3, rudder: 1}
      - - coefficient: 0.13876162376112008
          powers: {rudder: 1}
        - coefficient: -0.1745002443584046
          powers: {alpha: 1, rudder: 1}
        - coefficient: 20.440004998077725
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -10.908577362644218
          powers: {alpha: 1, beta: 6, rudder: 1}
      - - coefficient: 0.12284412503258116
          powers: {rudder: 1}
        - coefficient: -0.3742650963819425
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.10160776620762056
          powers: {rudder: 1}
        - coefficient: -0.1561935704019368
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.7305291272830546
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.07338679366299991
          powers: {rudder: 1}
        - coefficient: 0.1061077706064905
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.131780109758259
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.07505715840872228
          powers: {rudder: 1}
        - coefficient: 0.45615644772953656
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.2996621408560365
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.10436015553292799
          powers: {rudder: 1}
        - coefficient: -0.9723246257118254
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.07251128521035768
          powers: {rudder: 1}
        - coefficient: -0.5167239588724791
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.3382288704145615
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.5341489337499287
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.09547106236034739
          powers: {alpha: 2, rudder: 1}
        - coefficient: -15.188632760223685
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.41785602316197
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.6027694925175481
          powers: {beta: 4, rudder: 1}
      - - coefficient: 0.016305848838343764
          powers: {rudder: 1}
        - coefficient: -0.5559559334977985
          powers: {beta: 6, rudder: 1}
        - coefficient: 1.4982137287286275
          powers: {alpha: 1, rudder: 1}
        - coefficient: 68.39172714519952
          powers: {alpha: 3, rudder: 1}
        - coefficient: -3.8836119239320643
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 28.807939343159248
          powers: {alpha: 2, rudder: 1}
        - coefficient: 304.5338295548635
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -0.4601901432661234
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.11120210166073491
          powers: {rudder: 1}
        - coefficient: 484.9884934984594
          powers: {alpha: 3, rudder: 1}
        - coefficient: 2.097162611241656
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -4.3900595921441115
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -98.30602392019578
          powers: {alpha: 2, beta: 6, rudder: 1}
      - - coefficient: 0.3037506485524063
          powers: {rudder: 1}
        - coefficient: 5.072558239928707
          powers: {alpha: 1, rudder: 1}
        - coefficient: -2.4436865336694282
          powers: {beta: 2, rudder: 1}
        - coefficient: 27.649831983462423
          powers: {alpha: 2, rudder: 1}
        - coefficient: 3.325670591120057
          powers: {beta: 4, rudder: 1}
        - coefficient: 176.46830102687693
          powers: {alpha: 3, rudder: 1}
        - coefficient: -4.543257733301541
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 7.608389171135607
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: 0.9815132407214305
          powers: {rudder: 1}
        - coefficient: -149.2916944858576
          powers: {alpha: 2, rudder: 1}
        - coefficient: -4.744006607449108
          powers: {beta: 2, rudder: 1}
        - coefficient: 7.283946141918756
          powers: {beta: 4, rudder: 1}
        - coefficient: -917.2579036856524
          powers: {alpha: 3, rudder: 1}
        - coefficient: -25.960619210172425
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 44.07702451227181
          powers: {alpha: 1, beta: 4, rudder: 1}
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
      name: Cm_rudder+-30neg
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.14722505909579353
          powers: {rudder: 1}
        - coefficient: 4.876415511853355
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -0.13876162376112008
          powers: {rudder: 1}
        - coefficient: 0.1745002443584046
          powers: {alpha: 1, rudder: 1}
        - coefficient: -20.440004998077725
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 10.908577362644218
          powers: {alpha: 1, beta: 6, rudder: 1}
      - - coefficient: -0.12284412503258116
          powers: {rudder: 1}
        - coefficient: 0.3742650963819425
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.10160776620762056
          powers: {rudder: 1}
        - coefficient: 0.1561935704019368
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.7305291272830546
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.07338679366299991
          powers: {rudder: 1}
        - coefficient: -0.1061077706064905
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.131780109758259
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.07505715840872228
          powers: {rudder: 1}
        - coefficient: -0.45615644772953656
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.2996621408560365
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.10436015553292799
          powers: {rudder: 1}
        - coefficient: 0.9723246257118254
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.07251128521035768
          powers: {rudder: 1}
        - coefficient: 0.5167239588724791
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.3382288704145615
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: 0.5341489337499287
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.09547106236034739
          powers: {alpha: 2, rudder: 1}
        - coefficient: 15.188632760223685
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.41785602316197
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.6027694925175481
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.016305848838343764
          powers: {rudder: 1}
        - coefficient: 0.5559559334977985
          powers: {beta: 6, rudder: 1}
        - coefficient: -1.4982137287286275
          powers: {alpha: 1, rudder: 1}
        - coefficient: -68.39172714519952
          powers: {alpha: 3, rudder: 1}
        - coefficient: 3.8836119239320643
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -28.807939343159248
          powers: {alpha: 2, rudder: 1}
        - coefficient: -304.5338295548635
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 0.4601901432661234
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.11120210166073491
          powers: {rudder: 1}
        - coefficient: -484.9884934984594
          powers: {alpha: 3, rudder: 1}
        - coefficient: -2.097162611241656
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 4.3900595921441115
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 98.30602392019578
          powers: {alpha: 2, beta: 6, rudder: 1}
      - - coefficient: -0.3037506485524063
          powers: {rudder: 1}
        - coefficient: -5.072558239928707
          powers: {alpha: 1, rudder: 1}
        - coefficient: 2.4436865336694282
          powers: {beta: 2, rudder: 1}
        - coefficient: -27.649831983462423
          powers: {alpha: 2, rudder: 1}
        - coefficient: -3.325670591120057
          powers: {beta: 4, rudder: 1}
        - coefficient: -176.46830102687693
          powers: {alpha: 3, rudder: 1}
        - coefficient: 4.543257733301541
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -7.608389171135607
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: -0.9815132407214305
          powers: {rudder: 1}
        - coefficient: 149.2916944858576
          powers: {alpha: 2, rudder: 1}
        - coefficient: 4.744006607449108
          powers: {beta: 2, rudder: 1}
        - coefficient: -7.283946141918756
          powers: {beta: 4, rudder: 1}
        - coefficient: 917.2579036856524
          powers: {alpha: 3, rudder: 1}
        - coefficient: 25.960619210172425
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -44.07702451227181
          powers: {alpha: 1, beta: 4, rudder: 1}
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
      name: Cm_q_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.03490658503988659, 0.10471975511965978, 0.13962634015954636, 0.17453292519943295,
        0.20943951023931956, 0.24434609527920614, 0.2792526803190927, 0.33161255787892263, 0.4188790204786391,
        0.5235987755982988, 0.6981317007977318, 0.9599310885968813, 1.2217304763960306, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -47.972247071244155
          powers: {q_hat: 1}
        - coefficient: 39.22993034191907
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -43.25861988448128
          powers: {q_hat: 1}
        - coefficient: 46.36646832783897
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -40.01468508154104
          powers: {q_hat: 1}
        - coefficient: 46.412630695862504
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -261.38878769283434
          powers: {q_hat: 2}
        - coefficient: -6711.4568426658225
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: -37.945470780631744
          powers: {q_hat: 1}
        - coefficient: -496.9999419735418
          powers: {q_hat: 2}
        - coefficient: 100.32144013794617
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -1455539.2040860776
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -12784.631787304845
          powers: {q_hat: 3}
        - coefficient: 181613.85650645176
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: -31.273641903829965
          powers: {q_hat: 1}
        - coefficient: -144212.6210651955
          powers: {q_hat: 3}
        - coefficient: -6996142.223541572
          powers: {q_hat: 4}
        - coefficient: 109.96822383168954
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -1927828.791198626
          powers: {alpha: 1, q_hat: 3}
        - coefficient: 10988554.75434127
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -27.70564970746965
          powers: {q_hat: 1}
        - coefficient: 37630.28253412032
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -209969.23482173047
          powers: {q_hat: 3}
        - coefficient: 1442436.775199016
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -181447621059.26767
          powers: {q_hat: 6}
        - coefficient: -317403225.57989097
          powers: {alpha: 1, q_hat: 4}
      - - coefficient: -31.260278375929044
          powers: {q_hat: 1}
        - coefficient: 2488.9404795125206
          powers: {q_hat: 2}
        - coefficient: 53212.68746508653
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -173148.2665858726
          powers: {q_hat: 3}
        - coefficient: -80.57004249596163
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -33123028.14139155
          powers: {q_hat: 4}
      - - coefficient: -40.88443149706025
          powers: {q_hat: 1}
        - coefficient: 4632.550339336826
          powers: {q_hat: 2}
        - coefficient: -125.07770297622925
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 32754.138116360653
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -1069796.6078384717
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -38774568.576968774
          powers: {q_hat: 4}
      - - coefficient: -47.749104187574495
          powers: {q_hat: 1}
        - coefficient: 3344.6741835226285
          powers: {q_hat: 2}
        - coefficient: -130416.31006401502
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -111.02052391365824
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -26221.808677954177
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 496.7073312076614
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -52.36375639432931
          powers: {q_hat: 1}
        - coefficient: 954.9265832873253
          powers: {q_hat: 2}
        - coefficient: -23957.75165692429
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 138.13133995454706
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 284411.0668631033
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -14925056059.922386
          powers: {alpha: 3, q_hat: 4}
      - - coefficient: -44.82517561599354
          powers: {q_hat: 1}
        - coefficient: 67.11951331209013
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -6023.5541950855095
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 658.1726331079705
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -17056.867916029878
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 101353.28043881679
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -36.401254172973424
          powers: {q_hat: 1}
        - coefficient: 18.289709606987717
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -13.562303818484045
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -32.47618017673867
          powers: {q_hat: 1}
        - coefficient: 223.2692574567327
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -32.5694130610804
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -32.597762217243215
          powers: {q_hat: 1}
      - - coefficient: -32.58026657945347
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
      - - coefficient: 0.22211048898683133
          powers: {beta: 1}
        - coefficient: -0.21140372373246366
          powers: {beta: 3}
        - coefficient: -0.8854972428993049
          powers: {alpha: 2, beta: 1}
      - - coefficient: 0.21709999519810008
          powers: {beta: 1}
        - coefficient: -0.21233326859826368
          powers: {beta: 3}
        - coefficient: -0.1252554790195308
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.4409818357781571
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.45426603646398944
          powers: {alpha: 2, beta: 1}
        - coefficient: -9.703163737331144
          powers: {alpha: 2, beta: 5}
        - coefficient: -5.414049692025354
          powers: {alpha: 3, beta: 1}
        - coefficient: -66.43501319197472
          powers: {alpha: 3, beta: 5}
        - coefficient: 9.247391552225038
          powers: {alpha: 2, beta: 3}
        - coefficient: 58.936513268463344
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.4620984223382796
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.0022460737740682066
          powers: {beta: 5}
        - coefficient: -2.675326223875173e-16
          powers: {beta: 2}
        - coefficient: 5.665094634891098e-16
          powers: {beta: 4}
      - - coefficient: 0.18953447660518852
          powers: {beta: 1}
        - coefficient: -0.20089059178498536
          powers: {beta: 3}
        - coefficient: -0.007330427903836003
          powers: {alpha: 1, beta: 1}
        - coefficient: -3.06933673022516
          powers: {alpha: 1, beta: 3}
        - coefficient: 8.721538424526765
          powers: {alpha: 2, beta: 1}
        - coefficient: -76.79131087770041
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.06256550708077518
          powers: {beta: 5}
        - coefficient: 40.98642666909715
          powers: {alpha: 3, beta: 1}
        - coefficient: 99.59687657054522
          powers: {alpha: 2, beta: 5}
        - coefficient: 5.1465477179152
          powers: {alpha: 1, beta: 5}
        - coefficient: 86.56273089429037
          powers: {alpha: 3, beta: 5}
        - coefficient: -114.60201230345996
          powers: {alpha: 3, beta: 3}
        - coefficient: 1.0260973735530753e-13
          powers: {alpha: 2, beta: 4}
        - coefficient: -2.0344093158065636e-13
          powers: {alpha: 2, beta: 6}
      - - coefficient: 0.10185896846981296
          powers: {beta: 1}
        - coefficient: -0.2475459833990053
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.1702827636909098
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.01122172249034093
          powers: {beta: 3}
        - coefficient: 0.9107830502674057
          powers: {alpha: 1, beta: 5}
        - coefficient: -1.9586764911203989
          powers: {alpha: 2, beta: 1}
        - coefficient: -37.05632108391242
          powers: {alpha: 2, beta: 5}
        - coefficient: 27.96400369251222
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.0006908171288992115
          powers: {beta: 5}
        - coefficient: -85.9520132063037
          powers: {alpha: 3, beta: 1}
        - coefficient: -445.42939434606546
          powers: {alpha: 3, beta: 5}
        - coefficient: 417.8230221398269
          powers: {alpha: 3, beta: 3}
        - coefficient: -2.9039142347965566e-14
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.549521994413223e-14
          powers: {alpha: 1, beta: 4}
      - - coefficient: 0.02460347617769875
          powers: {beta: 1}
        - coefficient: -0.9434065593426691
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.28342124561517046
          powers: {beta: 3}
        - coefficient: 3.7305416013274297
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.2872578949118737
          powers: {beta: 5}
        - coefficient: -3.532669516143216
          powers: {alpha: 1, beta: 5}
        - coefficient: -27.450716447882908
          powers: {alpha: 2, beta: 3}
        - coefficient: 4.074346005510636
          powers: {alpha: 2, beta: 1}
        - coefficient: 27.3934172197458
          powers: {alpha: 2, beta: 5}
        - coefficient: -24.210387095364332
          powers: {alpha: 3, beta: 1}
        - coefficient: 162.1879211273684
          powers: {alpha: 3, beta: 3}
        - coefficient: -198.78628976941388
          powers: {alpha: 3, beta: 5}
        - coefficient: 8.578680324830627e-14
          powers: {alpha: 2, beta: 6}
        - coefficient: -4.949536490207484e-14
          powers: {alpha: 2, beta: 4}
      - - coefficient: 0.3715432613458777
          powers: {beta: 3}
        - coefficient: 0.02012999254224594
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.3156344155983118
          powers: {beta: 5}
        - coefficient: -0.034652258452828016
          powers: {beta: 1}
        - coefficient: 3.3038534222570397
          powers: {alpha: 2, beta: 1}
        - coefficient: -11.706437720033158
          powers: {alpha: 2, beta: 3}
        - coefficient: 8.184456525427123
          powers: {alpha: 3, beta: 5}
        - coefficient: 9.854931174128332
          powers: {alpha: 3, beta: 3}
        - coefficient: 11.808527547627728
          powers: {alpha: 2, beta: 5}
        - coefficient: -3.4306830424934796
          powers: {alpha: 3, beta: 1}
        - coefficient: -0.8362907749958944
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.865337868868948
          powers: {alpha: 1, beta: 5}
      - - coefficient: 0.19361796544600082
          powers: {beta: 3}
        - coefficient: 0.10553255928488872
          powers: {alpha: 1, beta: 5}
        - coefficient: 12.112757609228517
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.015764571827292476
          powers: {beta: 1}
        - coefficient: -0.12131562475209166
          powers: {beta: 5}
        - coefficient: -54.88637546855888
          powers: {alpha: 3, beta: 3}
        - coefficient: -15.695115937965763
          powers: {alpha: 2, beta: 5}
        - coefficient: -1.8597941160738416
          powers: {alpha: 2, beta: 1}
        - coefficient: 42.41792463485824
          powers: {alpha: 3, beta: 5}
        - coefficient: 0.02690429748512812
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.17560972229494176
          powers: {alpha: 1, beta: 3}
        - coefficient: 17.435056121200688
          powers: {alpha: 3, beta: 1}
      - - coefficient: -0.27030893188640553
          powers: {beta: 5}
        - coefficient: -9.700479938988511
          powers: {alpha: 3, beta: 1}
        - coefficient: 4.877975223339972
          powers: {alpha: 3, beta: 3}
        - coefficient: -1.1760538262087128
          powers: {alpha: 2, beta: 1}
        - coefficient: -6.712859820119568
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.2889847848558271
          powers: {beta: 3}
        - coefficient: -0.18839731236036505
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.6199424698516359
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.023025349583189816
          powers: {beta: 1}
        - coefficient: 15.567697468446267
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.7091142499542868
          powers: {alpha: 1, beta: 3}
        - coefficient: 15.68155071986321
          powers: {alpha: 3, beta: 5}
        - coefficient: 1.1513417139024434e-15
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.7085297522526097e-14
          powers: {alpha: 2, beta: 6}
      - - coefficient: -57.280421048241486
          powers: {alpha: 2, beta: 5}
        - coefficient: -4.81231217527034
          powers: {alpha: 2, beta: 1}
        - coefficient: 43.34946148850111
          powers: {alpha: 2, beta: 3}
        - coefficient: -223.42450074736053
          powers: {alpha: 3, beta: 5}
        - coefficient: -1.242412185551749
          powers: {alpha: 1, beta: 1}
        - coefficient: 3.6193995828904897
          powers: {alpha: 1, beta: 3}
        - coefficient: -2.238691832552382
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.22646464926460433
          powers: {beta: 5}
        - coefficient: -0.08544311178754545
          powers: {beta: 1}
        - coefficient: 154.13080435954933
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.12136648208089507
          powers: {beta: 3}
        - coefficient: -8.191085344844339
          powers: {alpha: 3, beta: 1}
        - coefficient: 1.8511596295452986e-15
          powers: {alpha: 1, beta: 4}
        - coefficient: -2.3487224450262142e-15
          powers: {alpha: 2, beta: 6}
      - - coefficient: -4.159721354925018
          powers: {beta: 5}
        - coefficient: -0.6515502235216224
          powers: {beta: 1}
        - coefficient: 3.8210094142478352
          powers: {beta: 3}
        - coefficient: 5.715399347077991
          powers: {alpha: 1, beta: 3}
        - coefficient: 17.694289119590525
          powers: {alpha: 2, beta: 1}
        - coefficient: -7.615104181443193
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.6004043402438113
          powers: {alpha: 1, beta: 1}
        - coefficient: 187.35077401721065
          powers: {alpha: 2, beta: 5}
        - coefficient: -145.02885603895118
          powers: {alpha: 2, beta: 3}
        - coefficient: -532.2595623721991
          powers: {alpha: 3, beta: 3}
        - coefficient: 72.41177606019825
          powers: {alpha: 3, beta: 1}
        - coefficient: 690.5361572549184
          powers: {alpha: 3, beta: 5}
        - coefficient: 2.7359186158995395e-17
          powers: {beta: 2}
        - coefficient: 1.289226076872378e-15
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - []
      - []
      - - coefficient: -9.815991330125764
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.0010739749186847137
          powers: {aileron: 1}
      - - coefficient: -0.015299958161107234
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.29879116420299034
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.12684375094469816
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.163758195193144
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.00602786929168848
          powers: {aileron: 1}
        - coefficient: 0.11668518699217013
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.3080388407407528
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.009793980254627993
          powers: {aileron: 1}
        - coefficient: 0.9474562404972783
          powers: {beta: 4, aileron: 1}
        - coefficient: 3.1936773645635226
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 0.1053002345994664
          powers: {alpha: 2, aileron: 1}
        - coefficient: 140.03678805670387
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.7887266278096395
          powers: {beta: 6, aileron: 1}
        - coefficient: -17.765645069262575
          powers: {alpha: 3, aileron: 1}
        - coefficient: -197.60032168961507
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -2.1056160097320626
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -27.766991827281327
          powers: {alpha: 3, aileron: 1}
        - coefficient: 3.3737967964043047
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.08688968271441352
          powers: {alpha: 1, aileron: 1}
        - coefficient: -10.309824482118062
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.6534510676019724
          powers: {beta: 6, aileron: 1}
        - coefficient: 8.847438646121601
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.3531116330798279
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.10820169633282185
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.007350334412940135
          powers: {aileron: 1}
        - coefficient: 1.4686351906868391
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.22695697758420694
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.7054987674820214
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1.9386522081148445
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -9.89374157553381
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.02957101964840712
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.1410477066208538
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.01074840856178929
          powers: {aileron: 1}
        - coefficient: 0.20836387465557807
          powers: {beta: 2, aileron: 1}
        - coefficient: -19.859985726080275
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.7274410577714194
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.8280755149679127
          powers: {beta: 6, aileron: 1}
        - coefficient: -5.581062926997776
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: -1.1598885366210139
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.007931800599160386
          powers: {aileron: 1}
        - coefficient: 0.21511912129080124
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.44394314224864534
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.5371578871608971
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.009711563350326436
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.0047896354380814014
          powers: {aileron: 1}
        - coefficient: -0.03712967745322626
          powers: {beta: 6, aileron: 1}
      - - coefficient: -0.0772191481680435
          powers: {aileron: 1}
        - coefficient: -0.39103960360030093
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.823077031268447
          powers: {alpha: 2, aileron: 1}
        - coefficient: -3.3138685748098493
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.2609788011325503
          powers: {aileron: 1}
        - coefficient: -1.967187777827854
          powers: {alpha: 1, aileron: 1}
        - coefficient: -8.02289545856061
          powers: {alpha: 2, aileron: 1}
        - coefficient: -117.24417006497553
          powers: {alpha: 3, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.9079708528941993
          powers: {beta: 5, aileron: 1}
        - coefficient: -4.461864868620601
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 6.661439459858104
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -15.746720739034457
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 98.6015739419522
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.0843041204496332
          powers: {beta: 3, aileron: 1}
        - coefficient: 5.782369362593761
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 1.2261870506371328
          powers: {beta: 3, aileron: 1}
        - coefficient: 2.739278807209242
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.673649372730123
          powers: {beta: 5, aileron: 1}
        - coefficient: -486.32615154072613
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 2.685034605842722
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.09023726129720205
          powers: {beta: 1, aileron: 1}
        - coefficient: -218.84898839307735
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -112.8191830652174
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 183.18469719768666
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -0.029777011527494436
          powers: {beta: 1, aileron: 1}
        - coefficient: -11.367960335681568
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 323.3997129488644
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 18.842956864855267
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.6736442491193011
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.823447676973283
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.300150226357591
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 10.525484477350563
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.18009088055809028
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.8859145663879175
          powers: {beta: 5, aileron: 1}
        - coefficient: -10.873312032774514
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -9.287267850746476
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.465470696786548
          powers: {beta: 3, aileron: 1}
      - - coefficient: -71.24476811453661
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.016887966036807985
          powers: {beta: 1, aileron: 1}
        - coefficient: -1.713242643385307
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.8829301362506455
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.5257718281627418
          powers: {beta: 3, aileron: 1}
        - coefficient: -31.569090967735097
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -2.5630390297145396
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.15765174436708526
          powers: {beta: 1, aileron: 1}
        - coefficient: -14.406681351357332
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -3.874167409166618
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.4506757583544198
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.5921578741647492
          powers: {beta: 5, aileron: 1}
        - coefficient: -7.433669199995892
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1.9796508867738623
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -114.29503384081863
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -0.2327279036480314
          powers: {beta: 1, aileron: 1}
        - coefficient: -21.81276249124934
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.10019384023175383
          powers: {beta: 3, aileron: 1}
        - coefficient: -2.5608490938895283
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3.4181608322269157
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 23.033308465588153
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 164.56273128475948
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -219.9385332639603
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.3375557997507754
          powers: {beta: 5, aileron: 1}
      - - coefficient: 1.9301875379816646
          powers: {beta: 5, aileron: 1}
        - coefficient: 846.8342625994649
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 25.1145770970943
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -2.214003112854758
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.22330076804498492
          powers: {beta: 1, aileron: 1}
        - coefficient: 4.659385915671297
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -21.5833167206605
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 20.72345895807385
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 18.551523727102662
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 6.647538177640621
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 52.90395808655075
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -44.57991133858855
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -27.659081780351965
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1.4685916740695437
          powers: {beta: 1, aileron: 1}
        - coefficient: -6.333501107279307
          powers: {beta: 3, aileron: 1}
        - coefficient: 51.43996650148044
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 6.701865229882319
          powers: {beta: 5, aileron: 1}
        - coefficient: -1200.420181861613
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 4207.48493863799
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -5120.77108525845
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 5.270642904530203
          powers: {beta: 1, aileron: 1}
        - coefficient: 43.653672031888966
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -17.844185518709004
          powers: {beta: 3, aileron: 1}
        - coefficient: -145.73641381233364
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 19.198141640682536
          powers: {beta: 5, aileron: 1}
        - coefficient: -117.83749254972221
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 157.30929904966092
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -306.5844482034454
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 418.10842674236176
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -4220.243324271864
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 19819.29061448902
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -20587.910104965402
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 11.478737625870888
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.93600212392072
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -25.31770870731878
          powers: {beta: 3, aileron: 1}
        - coefficient: 19.15835789063743
          powers: {beta: 5, aileron: 1}
        - coefficient: -326.2544127644714
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1244.7916809899423
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2691.6255961495353
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1143.0135903100092
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -185.43225904088408
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 142.00894454975614
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3997.788118122347
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 2416.262024440283
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 7.879232612025696
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.1584260723550885
          powers: {beta: 3, aileron: 1}
        - coefficient: -2619.0506978087606
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4017.04048729439
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -13.0206934405628
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 4578.491638555096
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 119.06289875862512
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1264.3441150568792
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -8.29467711713016
          powers: {beta: 5, aileron: 1}
        - coefficient: -10917.959854528766
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -125.39271944109723
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 1037.6874791919356
          powers: {alpha: 2, beta: 1, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.9079708528941993
          powers: {beta: 5, aileron: 1}
        - coefficient: 4.461864868620601
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -6.661439459858104
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 15.746720739034457
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -98.6015739419522
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.0843041204496332
          powers: {beta: 3, aileron: 1}
        - coefficient: -5.782369362593761
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -1.2261870506371328
          powers: {beta: 3, aileron: 1}
        - coefficient: -2.739278807209242
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1.673649372730123
          powers: {beta: 5, aileron: 1}
        - coefficient: 486.32615154072613
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -2.685034605842722
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.09023726129720205
          powers: {beta: 1, aileron: 1}
        - coefficient: 218.84898839307735
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 112.8191830652174
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -183.18469719768666
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 0.029777011527494436
          powers: {beta: 1, aileron: 1}
        - coefficient: 11.367960335681568
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -323.3997129488644
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -18.842956864855267
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.6736442491193011
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.823447676973283
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.300150226357591
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -10.525484477350563
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.18009088055809028
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.8859145663879175
          powers: {beta: 5, aileron: 1}
        - coefficient: 10.873312032774514
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 9.287267850746476
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.465470696786548
          powers: {beta: 3, aileron: 1}
      - - coefficient: 71.24476811453661
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.016887966036807985
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.713242643385307
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.8829301362506455
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.5257718281627418
          powers: {beta: 3, aileron: 1}
        - coefficient: 31.569090967735097
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 2.5630390297145396
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.15765174436708526
          powers: {beta: 1, aileron: 1}
        - coefficient: 14.406681351357332
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 3.874167409166618
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.4506757583544198
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.5921578741647492
          powers: {beta: 5, aileron: 1}
        - coefficient: 7.433669199995892
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1.9796508867738623
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 114.29503384081863
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 0.2327279036480314
          powers: {beta: 1, aileron: 1}
        - coefficient: 21.81276249124934
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.10019384023175383
          powers: {beta: 3, aileron: 1}
        - coefficient: 2.5608490938895283
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3.4181608322269157
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -23.033308465588153
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -164.56273128475948
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 219.9385332639603
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.3375557997507754
          powers: {beta: 5, aileron: 1}
      - - coefficient: -1.9301875379816646
          powers: {beta: 5, aileron: 1}
        - coefficient: -846.8342625994649
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -25.1145770970943
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 2.214003112854758
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.22330076804498492
          powers: {beta: 1, aileron: 1}
        - coefficient: -4.659385915671297
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 21.5833167206605
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -20.72345895807385
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -18.551523727102662
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -6.647538177640621
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -52.90395808655075
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 44.57991133858855
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 27.659081780351965
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1.4685916740695437
          powers: {beta: 1, aileron: 1}
        - coefficient: 6.333501107279307
          powers: {beta: 3, aileron: 1}
        - coefficient: -51.43996650148044
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -6.701865229882319
          powers: {beta: 5, aileron: 1}
        - coefficient: 1200.420181861613
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -4207.48493863799
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 5120.77108525845
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -5.270642904530203
          powers: {beta: 1, aileron: 1}
        - coefficient: -43.653672031888966
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 17.844185518709004
          powers: {beta: 3, aileron: 1}
        - coefficient: 145.73641381233364
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -19.198141640682536
          powers: {beta: 5, aileron: 1}
        - coefficient: 117.83749254972221
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -157.30929904966092
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 306.5844482034454
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -418.10842674236176
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 4220.243324271864
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -19819.29061448902
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 20587.910104965402
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -11.478737625870888
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.93600212392072
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 25.31770870731878
          powers: {beta: 3, aileron: 1}
        - coefficient: -19.15835789063743
          powers: {beta: 5, aileron: 1}
        - coefficient: 326.2544127644714
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1244.7916809899423
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2691.6255961495353
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1143.0135903100092
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 185.43225904088408
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -142.00894454975614
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -3997.788118122347
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -2416.262024440283
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -7.879232612025696
          powers: {beta: 1, aileron: 1}
        - coefficient: -1.1584260723550885
          powers: {beta: 3, aileron: 1}
        - coefficient: 2619.0506978087606
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -4017.04048729439
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 13.0206934405628
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -4578.491638555096
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -119.06289875862512
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1264.3441150568792
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 8.29467711713016
          powers: {beta: 5, aileron: 1}
        - coefficient: 10917.959854528766
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 125.39271944109723
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -1037.6874791919356
          powers: {alpha: 2, beta: 1, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.4286966300282939
          powers: {alpha: 1, beta: 4, aileron: 1}
      - []
      - - coefficient: 8.957292725049998
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.1421783861089896
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.00015193245679652776
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.2845233155989995
          powers: {alpha: 3, aileron: 1}
        - coefficient: 45.63280185447202
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.3549814901104408
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.027044910233726373
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.249574747711129
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.0025067209614804196
          powers: {aileron: 1}
        - coefficient: -0.6627974910373063
          powers: {alpha: 2, aileron: 1}
        - coefficient: -10.07553785633695
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -179.60440074046073
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -0.0030955322841250085
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.06255950106910017
          powers: {beta: 2, aileron: 1}
        - coefficient: 16.421828307083032
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -6.403348282147246
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.09692866742973115
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.39788499069823907
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.15042443299668717
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.6354353042429607
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.459822780081519
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.04283411529496811
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.11276928155486994
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -9.138327145757701
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.0010001188568324153
          powers: {aileron: 1}
        - coefficient: -0.3100086438327787
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: 0.004713140240918537
          powers: {aileron: 1}
        - coefficient: -1.1282348760999517
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.011335979819158157
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.3085785796245397
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -2.8527604026906026
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 3.5624695967460904
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.1767543868085591
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.08358476476850786
          powers: {beta: 4, aileron: 1}
        - coefficient: -25.48997203729503
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 29.02163479923077
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 0.01071395940121453
          powers: {aileron: 1}
        - coefficient: -0.02413298154211437
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.10601448789087392
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.6660138464521719
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.5573859123851769
          powers: {alpha: 2, aileron: 1}
        - coefficient: -14.864780461875155
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.4616281622159978
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.4006819127530169
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.03673222910882476
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.012120113111847387
          powers: {aileron: 1}
        - coefficient: -1.6577019048088333
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.12182640841990149
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.3976024796650881
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.4032379350238138
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -0.1534334874764257
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.4111157383394469
          powers: {beta: 6, aileron: 1}
        - coefficient: -4.580529560877574
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.5505444420995006
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.010279732019115953
          powers: {aileron: 1}
        - coefficient: 11.061397876891693
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.42119179168311194
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.20854616133042087
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.44822036058313036
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.003761406493201829
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.005447646918126982
          powers: {aileron: 1}
        - coefficient: 0.017191878193017172
          powers: {beta: 6, aileron: 1}
      - - coefficient: 0.04016147118299769
          powers: {aileron: 1}
        - coefficient: 0.1753316903876503
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.3759068918899968
          powers: {alpha: 2, aileron: 1}
        - coefficient: 2.070204688142339
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.13048647881431558
          powers: {aileron: 1}
        - coefficient: 0.9852164631592073
          powers: {alpha: 1, aileron: 1}
        - coefficient: 4.140613111305356
          powers: {alpha: 2, aileron: 1}
        - coefficient: 59.8784241475955
          powers: {alpha: 3, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 533.8286770532634
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.18804775679996746
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.1045085963715275
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -231.68555197128788
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 11.73930702865852
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -6.27370771383396
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.19328784782586994
          powers: {beta: 5, aileron: 1}
        - coefficient: -13.123063133727499
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.4976356789986154
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -149.2473423823246
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.009602633448139074
          powers: {beta: 1, aileron: 1}
      - - coefficient: -5.95365312468067
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.7824979767773872
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.4290988255523733
          powers: {beta: 3, aileron: 1}
        - coefficient: 132.9004120428771
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 2.332453424276751
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1.8300037263543056
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 49.73391881692228
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.015496617828284688
          powers: {beta: 1, aileron: 1}
        - coefficient: -133.92141965057024
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 86.06141163414958
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 17.90675973491652
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1.4079622881868796
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -5.806758813641966
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -131.31701927264209
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.02303542663387525
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.5095874495983531
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.18019390452355966
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -4.210621676667739
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.008143513541698537
          powers: {beta: 1, aileron: 1}
      - - coefficient: 0.23048964717658244
          powers: {beta: 5, aileron: 1}
        - coefficient: 3.8333704125225285
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.0113093499428406
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.3458348545939818
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1.987445780681645
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -77.94551967748426
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 0.3579582955611917
          powers: {beta: 5, aileron: 1}
        - coefficient: 10.451852913901888
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -12.498272500273774
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.5119970722111471
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.4246868685902186
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.07136932723708946
          powers: {beta: 3, aileron: 1}
        - coefficient: -8.001635140181433
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 0.4453094799597255
          powers: {beta: 3, aileron: 1}
        - coefficient: 2.1788145891816755
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2.703156976675573
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.3029399308379186
          powers: {beta: 5, aileron: 1}
        - coefficient: -2.1349336147291793
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -14.341575117136466
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 0.4422931261202946
          powers: {beta: 3, aileron: 1}
        - coefficient: -38.50242805696854
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1.594200766169173
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -728.563073121729
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.4759695132423798
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.17467490309596287
          powers: {beta: 5, aileron: 1}
        - coefficient: 9.628421028172005
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 207.84610020260988
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 0.33613746526438365
          powers: {beta: 3, aileron: 1}
        - coefficient: 151.30494978169847
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -49.112261583722464
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -91.21597742142649
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.3298014013686692
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -391.4944002881466
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -3.745739367388429
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 56.557624511722636
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.1570059082215194
          powers: {beta: 1, aileron: 1}
        - coefficient: -291.32117942862277
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 235.9908909546278
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -7.880850872764064
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.6455598420372589
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.0001811078766232
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.6558723610917422
          powers: {beta: 3, aileron: 1}
        - coefficient: 299.8270841545277
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -985.4520598847455
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 1910.0770880223663
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 61.93619849738478
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -20.156147496972995
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1.5744739138687192
          powers: {beta: 1, aileron: 1}
        - coefficient: -90.68127095252272
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 4.966850955519049
          powers: {beta: 3, aileron: 1}
        - coefficient: -6.712872345918661
          powers: {beta: 5, aileron: 1}
        - coefficient: 3188.246732743737
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -16892.60716295441
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 256.67730890319655
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -275.15058896893095
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 73.7668467635488
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 18633.66444482113
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -3.4402466532406426
          powers: {beta: 1, aileron: 1}
        - coefficient: 18.793388870460614
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -184.08462554559767
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 226.10790043199378
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 211.48460661313416
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -951.3457714558693
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2.0422589478935267
          powers: {beta: 5, aileron: 1}
        - coefficient: 1001.2295738332624
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1081.643897557849
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -4738.00392223498
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 968.0802212790245
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.9482204198148708
          powers: {beta: 3, aileron: 1}
      - - coefficient: 1.0133018793509188
          powers: {beta: 1, aileron: 1}
        - coefficient: 5575.291081480637
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -28.76796087264406
          powers: {beta: 3, aileron: 1}
        - coefficient: 35.384828875342535
          powers: {beta: 5, aileron: 1}
        - coefficient: 1477.9249156337146
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 21.869598010126804
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -837.9015226302104
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -150.1567228423454
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 171.15700545695265
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2285.820671911646
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1897.0648614319168
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -546.1869688844395
          powers: {alpha: 2, beta: 1, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -533.8286770532634
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.18804775679996746
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.1045085963715275
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 231.68555197128788
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -11.73930702865852
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 6.27370771383396
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.19328784782586994
          powers: {beta: 5, aileron: 1}
        - coefficient: 13.123063133727499
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.4976356789986154
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 149.2473423823246
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.009602633448139074
          powers: {beta: 1, aileron: 1}
      - - coefficient: 5.95365312468067
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.7824979767773872
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.4290988255523733
          powers: {beta: 3, aileron: 1}
        - coefficient: -132.9004120428771
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -2.332453424276751
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1.8300037263543056
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -49.73391881692228
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.015496617828284688
          powers: {beta: 1, aileron: 1}
        - coefficient: 133.92141965057024
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -86.06141163414958
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -17.90675973491652
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1.4079622881868796
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 5.806758813641966
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 131.31701927264209
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.02303542663387525
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.5095874495983531
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.18019390452355966
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 4.210621676667739
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.008143513541698537
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.23048964717658244
          powers: {beta: 5, aileron: 1}
        - coefficient: -3.8333704125225285
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.0113093499428406
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.3458348545939818
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1.987445780681645
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 77.94551967748426
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -0.3579582955611917
          powers: {beta: 5, aileron: 1}
        - coefficient: -10.451852913901888
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 12.498272500273774
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.5119970722111471
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.4246868685902186
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.07136932723708946
          powers: {beta: 3, aileron: 1}
        - coefficient: 8.001635140181433
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.4453094799597255
          powers: {beta: 3, aileron: 1}
        - coefficient: -2.1788145891816755
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2.703156976675573
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.3029399308379186
          powers: {beta: 5, aileron: 1}
        - coefficient: 2.1349336147291793
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 14.341575117136466
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.4422931261202946
          powers: {beta: 3, aileron: 1}
        - coefficient: 38.50242805696854
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1.594200766169173
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 728.563073121729
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.4759695132423798
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.17467490309596287
          powers: {beta: 5, aileron: 1}
        - coefficient: -9.628421028172005
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -207.84610020260988
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.33613746526438365
          powers: {beta: 3, aileron: 1}
        - coefficient: -151.30494978169847
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 49.112261583722464
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 91.21597742142649
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.3298014013686692
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 391.4944002881466
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 3.745739367388429
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -56.557624511722636
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.1570059082215194
          powers: {beta: 1, aileron: 1}
        - coefficient: 291.32117942862277
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -235.9908909546278
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 7.880850872764064
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.6455598420372589
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1.0001811078766232
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.6558723610917422
          powers: {beta: 3, aileron: 1}
        - coefficient: -299.8270841545277
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 985.4520598847455
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -1910.0770880223663
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -61.93619849738478
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 20.156147496972995
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.5744739138687192
          powers: {beta: 1, aileron: 1}
        - coefficient: 90.68127095252272
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -4.966850955519049
          powers: {beta: 3, aileron: 1}
        - coefficient: 6.712872345918661
          powers: {beta: 5, aileron: 1}
        - coefficient: -3188.246732743737
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 16892.60716295441
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -256.67730890319655
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 275.15058896893095
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -73.7668467635488
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -18633.66444482113
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 3.4402466532406426
          powers: {beta: 1, aileron: 1}
        - coefficient: -18.793388870460614
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 184.08462554559767
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -226.10790043199378
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -211.48460661313416
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 951.3457714558693
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2.0422589478935267
          powers: {beta: 5, aileron: 1}
        - coefficient: -1001.2295738332624
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1081.643897557849
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 4738.00392223498
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -968.0802212790245
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.9482204198148708
          powers: {beta: 3, aileron: 1}
      - - coefficient: -1.0133018793509188
          powers: {beta: 1, aileron: 1}
        - coefficient: -5575.291081480637
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 28.76796087264406
          powers: {beta: 3, aileron: 1}
        - coefficient: -35.384828875342535
          powers: {beta: 5, aileron: 1}
        - coefficient: -1477.9249156337146
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -21.869598010126804
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 837.9015226302104
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 150.1567228423454
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -171.15700545695265
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2285.820671911646
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1897.0648614319168
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 546.1869688844395
          powers: {alpha: 2, beta: 1, aileron: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.06695803233873839
          powers: {rudder: 1}
        - coefficient: 0.3710547549774192
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.4242866560147781
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.0604013548659145
          powers: {rudder: 1}
        - coefficient: 0.30426908117170914
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.3344947482063067
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.05822670489446827
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.1746147394180106
          powers: {alpha: 1, beta: 2, rudder: 1}
      - - coefficient: -0.05181036631668102
          powers: {rudder: 1}
        - coefficient: 0.24942098586213146
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.28592029893576376
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.09488140584287048
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.9351319267870427
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.8742193063638484
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 12.358985143563842
          powers: {alpha: 3, rudder: 1}
        - coefficient: 1.941887118194756
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -9.954523744152583
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 1.0237475087942824
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.0414939831933067
          powers: {rudder: 1}
        - coefficient: 0.13634778214577206
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.14770682013151543
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.206692721065979
          powers: {alpha: 1, rudder: 1}
        - coefficient: -1.2477679962435457
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 1.0312463880751734
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: -0.029850672901228937
          powers: {rudder: 1}
        - coefficient: 0.03134372586344486
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.2512445942871987
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -0.023009972469878893
          powers: {rudder: 1}
        - coefficient: 0.07138932544610943
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.01917704028410184
          powers: {beta: 2, rudder: 1}
      - - coefficient: -0.012249273062560533
          powers: {rudder: 1}
        - coefficient: -0.2820672027398577
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.20487093328090938
          powers: {beta: 6, rudder: 1}
        - coefficient: -0.010464841016871031
          powers: {rudder: 1}
        - coefficient: -0.8926663617541393
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 0.022604223104453335
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -93.32357240950805
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.361843036594665
          powers: {beta: 6, rudder: 1}
        - coefficient: 0.024554036031464582
          powers: {alpha: 1, rudder: 1}
        - coefficient: 27.3508633986997
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -8.56382044993369
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -51.47633524753111
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.009771390393792814
          powers: {alpha: 1, rudder: 1}
        - coefficient: 16.16446407443254
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.21377200129664148
          powers: {beta: 6, rudder: 1}
        - coefficient: -0.0013076278519317537
          powers: {rudder: 1}
        - coefficient: -699.3714627958932
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 7.592502999653948
          powers: {alpha: 3, rudder: 1}
        - coefficient: 85.92197798618731
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 0.04983469008079741
          powers: {beta: 2, rudder: 1}
        - coefficient: 1256.0422822099918
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: 421.4883506710689
          powers: {alpha: 3, rudder: 1}
        - coefficient: -1016.2743214841879
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.13535917073149775
          powers: {alpha: 1, rudder: 1}
        - coefficient: 67.60164997736837
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -0.3038003294509158
          powers: {beta: 2, rudder: 1}
        - coefficient: 4.914379558689047
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.011294614000600275
          powers: {rudder: 1}
        - coefficient: 12.694553733363039
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -6.4342488241814655
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.4794419465887969
          powers: {beta: 4, rudder: 1}
        - coefficient: -135.3535937995323
          powers: {alpha: 2, beta: 6, rudder: 1}
      - - coefficient: 5.462715222518642
          powers: {alpha: 1, rudder: 1}
        - coefficient: 28.999204195001177
          powers: {alpha: 2, rudder: 1}
        - coefficient: -14.548900324807827
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -103.80675677500608
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.07594605839472728
          powers: {rudder: 1}
        - coefficient: -0.29582115769578676
          powers: {beta: 2, rudder: 1}
        - coefficient: 81.57816886870344
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.5214857422452271
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: 1.1320593994461796
          powers: {rudder: 1}
        - coefficient: 6.5656288560306
          powers: {alpha: 1, rudder: 1}
        - coefficient: -4.050069662765802
          powers: {beta: 2, rudder: 1}
        - coefficient: -30.467274093767635
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 75.27215367210044
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 26.143939304381124
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -107.20004663704651
          powers: {alpha: 3, rudder: 1}
        - coefficient: 2.0832383091479834
          powers: {beta: 4, rudder: 1}
        - coefficient: 97.01804460329417
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -34.51741372046113
          powers: {alpha: 2, rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.1767679418519388
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.17709413737455454
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.37321471787547295
          powers: {beta: 3, rudder: 1}
        - coefficient: 33.88690767527179
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -12.099845993663676
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -0.033769001502048694
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.19835174713727474
          powers: {beta: 5, rudder: 1}
        - coefficient: 11.454879931312021
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -15.36406239508914
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1.691739255920863
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 0.8120689087268215
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.8969209486874549
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.0781503257441021
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.3700012847117962
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.2813704337911127
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.023126468438153157
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.6179558085267122
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.47890478125548736
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.5746327744686748
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.05745559569469555
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.4014044584829616
          powers: {beta: 3, rudder: 1}
        - coefficient: -6.551032088724709
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.4060625048276648
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.271321784346067
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.18076496978592527
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.1223084414620148
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.07811044241048923
          powers: {beta: 1, rudder: 1}
        - coefficient: -21.372101404517274
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -366.6715517671672
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -0.2138186736397487
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.33409686032587327
          powers: {beta: 5, rudder: 1}
        - coefficient: 592.3890554820799
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 55.37422041066775
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -431.0069539519309
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 24.10845546084961
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 3.9780862809362714
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 37.9171143199129
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 9.151071286525609
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -43.45868527794226
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 2.9664960461951546
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.7296716995412251
          powers: {beta: 1, rudder: 1}
        - coefficient: -3.1535688991489033
          powers: {beta: 3, rudder: 1}
        - coefficient: -46.49945971283479
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 9640.321021209193
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 410.15414120054766
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -5931.826148692953
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: 4.8736828016184734
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.3864636513853499
          powers: {beta: 1, rudder: 1}
        - coefficient: -6.03120667643725
          powers: {beta: 3, rudder: 1}
        - coefficient: 41.207413742349715
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -0.3232670951310514
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 12.24399439333598
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -53.01632282144322
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -2.315686780222291
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 73.86331821719027
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 120.85791070428968
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -17.1660403069619
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -148.92532611006345
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 2009.2968515264051
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -2358.0307633055236
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -329.1532990153148
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 3.4618310406212607
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.338525151422431
          powers: {beta: 1, rudder: 1}
        - coefficient: -5.02616857680905
          powers: {beta: 3, rudder: 1}
        - coefficient: -6149.043272457005
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -1340.59143372241
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 6657.084700390565
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: 40.00449978633671
          powers: {beta: 3, rudder: 1}
        - coefficient: -391.41432517141834
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -5.984993447929692
          powers: {beta: 1, rudder: 1}
        - coefficient: -48.68180867119818
          powers: {beta: 5, rudder: 1}
        - coefficient: 341.855636914677
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -57.16277657460214
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -711.7247668933863
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 2970.424269326281
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 470.91434361674874
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -2729.5562564045076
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.1767679418519388
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.17709413737455454
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.37321471787547295
          powers: {beta: 3, rudder: 1}
        - coefficient: -33.88690767527179
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 12.099845993663676
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.033769001502048694
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.19835174713727474
          powers: {beta: 5, rudder: 1}
        - coefficient: -11.454879931312021
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 15.36406239508914
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 1.691739255920863
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: -0.8120689087268215
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.8969209486874549
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.0781503257441021
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.3700012847117962
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.2813704337911127
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.023126468438153157
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.6179558085267122
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.47890478125548736
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.5746327744686748
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.05745559569469555
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.4014044584829616
          powers: {beta: 3, rudder: 1}
        - coefficient: 6.551032088724709
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.4060625048276648
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.271321784346067
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.18076496978592527
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.1223084414620148
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.07811044241048923
          powers: {beta: 1, rudder: 1}
        - coefficient: 21.372101404517274
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 366.6715517671672
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 0.2138186736397487
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.33409686032587327
          powers: {beta: 5, rudder: 1}
        - coefficient: -592.3890554820799
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -55.37422041066775
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 431.0069539519309
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -24.10845546084961
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -3.9780862809362714
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: -37.9171143199129
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -9.151071286525609
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 43.45868527794226
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -2.9664960461951546
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.7296716995412251
          powers: {beta: 1, rudder: 1}
        - coefficient: 3.1535688991489033
          powers: {beta: 3, rudder: 1}
        - coefficient: 46.49945971283479
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -9640.321021209193
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -410.15414120054766
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 5931.826148692953
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: -4.8736828016184734
          powers: {beta: 5, rudder: 1}
        - coefficient: -1.3864636513853499
          powers: {beta: 1, rudder: 1}
        - coefficient: 6.03120667643725
          powers: {beta: 3, rudder: 1}
        - coefficient: -41.207413742349715
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 0.3232670951310514
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -12.24399439333598
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 53.01632282144322
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 2.315686780222291
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -73.86331821719027
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -120.85791070428968
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 17.1660403069619
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 148.92532611006345
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -2009.2968515264051
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 2358.0307633055236
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 329.1532990153148
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -3.4618310406212607
          powers: {beta: 5, rudder: 1}
        - coefficient: -1.338525151422431
          powers: {beta: 1, rudder: 1}
        - coefficient: 5.02616857680905
          powers: {beta: 3, rudder: 1}
        - coefficient: 6149.043272457005
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 1340.59143372241
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -6657.084700390565
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: -40.00449978633671
          powers: {beta: 3, rudder: 1}
        - coefficient: 391.41432517141834
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 5.984993447929692
          powers: {beta: 1, rudder: 1}
        - coefficient: 48.68180867119818
          powers: {beta: 5, rudder: 1}
        - coefficient: -341.855636914677
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 57.16277657460214
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 711.7247668933863
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -2970.424269326281
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -470.91434361674874
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 2729.5562564045076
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.10530367085144475
          powers: {rudder: 1}
        - coefficient: 0.09627844482868729
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.27166658374997027
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.10887596619366102
          powers: {rudder: 1}
        - coefficient: 0.12015998895411358
          powers: {beta: 2, rudder: 1}
        - coefficient: -0.04241267096663695
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.04437352020654178
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.1126144402040977
          powers: {rudder: 1}
        - coefficient: 0.13921897728487373
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.04194728725937383
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1.5147793542330004
          powers: {alpha: 2, rudder: 1}
        - coefficient: 6.110775324003661
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.06595825055651088
          powers: {beta: 4, rudder: 1}
        - coefficient: -4.680570327276364
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -48.3064708667419
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -0.09440850328586485
          powers: {rudder: 1}
        - coefficient: 0.34750161813369274
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.09415521200957962
          powers: {beta: 2, rudder: 1}
        - coefficient: -1.3222369851204852
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.797593341536382
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 0.4250356628201748
          powers: {alpha: 2, rudder: 1}
        - coefficient: -3.0365207869322353
          powers: {alpha: 3, rudder: 1}
        - coefficient: -327.3260039428789
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -10.519515212853285
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 19.402500409012703
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 677.0555284096973
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -0.06061951811817094
          powers: {beta: 4, rudder: 1}
      - - coefficient: -0.058658369852976705
          powers: {rudder: 1}
        - coefficient: 0.19856102917850846
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.4444383074855641
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -1.1656202266982763
          powers: {alpha: 2, rudder: 1}
        - coefficient: -27.882094805670445
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.11428595346116918
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.19961308266099947
          powers: {beta: 4, rudder: 1}
        - coefficient: 18.465230097408337
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.2512368322207511
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: -0.04427857883729653
          powers: {rudder: 1}
        - coefficient: 0.03622315457804746
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.04397581174653531
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.07453270391082552
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.12548327515213728
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.8591710018942177
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -1.428926000999283
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 3.571888880204646
          powers: {alpha: 3, rudder: 1}
      - - coefficient: -0.0384142866698039
          powers: {rudder: 1}
        - coefficient: 0.10789720971217723
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.4346675684978701
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -0.0985530867248351
          powers: {alpha: 2, rudder: 1}
        - coefficient: -3.1765320634154315
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -3.8941541840454046
          powers: {alpha: 3, rudder: 1}
        - coefficient: -10.441635610848516
          powers: {alpha: 3, beta: 6, rudder: 1}
      - - coefficient: -0.024290214183708303
          powers: {rudder: 1}
        - coefficient: 0.14078107520544395
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.07351227852521916
          powers: {beta: 4, rudder: 1}
        - coefficient: -1.1072563418479764
          powers: {alpha: 1, beta: 4, rudder: 1}
      - - coefficient: -0.009813689568842345
          powers: {rudder: 1}
        - coefficient: -0.017255704139961366
          powers: {beta: 2, rudder: 1}
        - coefficient: 0.20852221574765178
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.08486253477638171
          powers: {beta: 4, rudder: 1}
        - coefficient: 30.935191467138026
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 2.4592333803323116
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 162.99321879416638
          powers: {alpha: 3, rudder: 1}
        - coefficient: -0.038993190320615496
          powers: {beta: 2, rudder: 1}
        - coefficient: -52.31075316716262
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 0.06816312852295613
          powers: {alpha: 1, rudder: 1}
        - coefficient: 4.848604386799855
          powers: {alpha: 2, rudder: 1}
        - coefficient: 1383.8449825811965
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 2.961945366339832
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -640.0476538103795
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 70.7255680156221
          powers: {alpha: 2, beta: 4, rudder: 1}
      - - coefficient: -1335.3357902406156
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -5.306638171775138
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 36.27415462209682
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -0.16596792236003663
          powers: {beta: 4, rudder: 1}
        - coefficient: 1782.1717244444726
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 4.118537694488399
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 0.21801442050766734
          powers: {beta: 2, rudder: 1}
        - coefficient: -33.1399816543581
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.0065109742799067056
          powers: {rudder: 1}
        - coefficient: -14.03772998947834
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -13.954091897150219
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -97.93179822818523
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 17.303752357208865
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 113.34892969982768
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.571395069435639
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.5042257929800125
          powers: {beta: 2, rudder: 1}
        - coefficient: 6.5350953097781135
          powers: {alpha: 2, rudder: 1}
        - coefficient: 0.6821616248217196
          powers: {beta: 4, rudder: 1}
        - coefficient: 112.38464530857506
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -3.0146022281863853
          powers: {beta: 2, rudder: 1}
        - coefficient: 22.03813897271669
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 26.851252835979295
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -0.08989185100074068
          powers: {rudder: 1}
        - coefficient: -0.6605238712291273
          powers: {alpha: 1, rudder: 1}
        - coefficient: 1147.1296248227425
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: -18.32645503096367
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 3.6355240267088167
          powers: {beta: 4, rudder: 1}
        - coefficient: -531.408800502781
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 3.839398118112944
          powers: {alpha: 3, rudder: 1}
        - coefficient: -7.351221828821628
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.07450164728851048
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.0540698551983223
          powers: {beta: 5, rudder: 1}
      - - coefficient: -0.07659202795615122
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.03682166720685381
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.2019498093157108
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: -0.04331177006041742
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.9591001909695507
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -4.609639708945308
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -583.6670264903207
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 540.8214391195122
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -0.11796099757734388
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.15889876733852398
          powers: {beta: 5, rudder: 1}
        - coefficient: 5.089619958983878
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -98.54623406756778
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -0.2728292070464821
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.2867467764311933
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.07886843040085148
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.3407933515425082
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.0033960763988916433
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.2657062041177441
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.03174085177862023
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.23038277156717946
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.02137575013962863
          powers: {beta: 1, rudder: 1}
      - - coefficient: -0.27004314244435473
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.09600972928064434
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 0.03351764661398324
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.24488387619622592
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.5794957380725139
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: -0.06569126313244002
          powers: {beta: 3, rudder: 1}
        - coefficient: 1.6824726646792578
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -1.5634348162662517
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -8.774576796972191
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 5.208010566364684
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -0.4198968558424738
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: -0.025551835404080837
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.021873005563081922
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.5153482840921143
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 1.1822959682566663
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.07672380158716938
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.2613481398722749
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.31275302951600453
          powers: {beta: 5, rudder: 1}
        - coefficient: 254.11192004512
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -120.7492458487597
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -0.2696704213369863
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.5175174767227597
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.6671043325002904
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: -0.06046253830601566
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.16983801206770516
          powers: {beta: 3, rudder: 1}
        - coefficient: 2.9816436981309042
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1.676580754267866
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.15598768230573298
          powers: {beta: 5, rudder: 1}
        - coefficient: 2.332895891726489
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -27.653052696687027
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 128.68393014946693
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -1039.8564553986114
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -547.5758506333182
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 1766.4157388914302
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: -0.18978085613184467
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.03408693495435647
          powers: {beta: 5, rudder: 1}
        - coefficient: -6065.827674578189
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 8567.354199910398
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 792.9258858833516
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 55.20890329475984
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 68.48208139066014
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.0013371921583250218
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.36077735473946126
          powers: {beta: 3, rudder: 1}
        - coefficient: -179.31012667571446
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: -1.0149600874788047
          powers: {beta: 3, rudder: 1}
        - coefficient: 264.58661702160174
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -47.38825388807049
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 7.2865792820369055
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 57.378903142275874
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 1.6330786308346081
          powers: {beta: 5, rudder: 1}
        - coefficient: 182.26614766678725
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -88.83916687870725
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -26.745343268478408
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 73.23336899943776
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -1476.348038483301
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: -15.907647723514282
          powers: {beta: 3, rudder: 1}
        - coefficient: 135.29749066703772
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 2.5486095905135397
          powers: {beta: 1, rudder: 1}
        - coefficient: 18.62450249695013
          powers: {beta: 5, rudder: 1}
        - coefficient: 21.776798213344843
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -121.30591377360007
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 104.17395664138168
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 3.245361188246446
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -18.540227418605085
          powers: {alpha: 2, beta: 3, rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 0.07450164728851048
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.0540698551983223
          powers: {beta: 5, rudder: 1}
      - - coefficient: 0.07659202795615122
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.03682166720685381
          powers: {beta: 5, rudder: 1}
        - coefficient: -1.2019498093157108
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: 0.04331177006041742
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.9591001909695507
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 4.609639708945308
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 583.6670264903207
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -540.8214391195122
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 0.11796099757734388
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.15889876733852398
          powers: {beta: 5, rudder: 1}
        - coefficient: -5.089619958983878
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 98.54623406756778
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 0.2728292070464821
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.2867467764311933
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.07886843040085148
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.3407933515425082
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.0033960763988916433
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.2657062041177441
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.03174085177862023
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.23038277156717946
          powers: {beta: 5, rudder: 1}
        - coefficient: -0.02137575013962863
          powers: {beta: 1, rudder: 1}
      - - coefficient: 0.27004314244435473
          powers: {beta: 3, rudder: 1}
        - coefficient: -0.09600972928064434
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -0.03351764661398324
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.24488387619622592
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.5794957380725139
          powers: {alpha: 2, beta: 1, rudder: 1}
      - - coefficient: 0.06569126313244002
          powers: {beta: 3, rudder: 1}
        - coefficient: -1.6824726646792578
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 1.5634348162662517
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 8.774576796972191
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -5.208010566364684
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 0.4198968558424738
          powers: {alpha: 1, beta: 1, rudder: 1}
      - - coefficient: 0.025551835404080837
          powers: {beta: 1, rudder: 1}
        - coefficient: 0.021873005563081922
          powers: {beta: 5, rudder: 1}
        - coefficient: 0.5153482840921143
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -1.1822959682566663
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.07672380158716938
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.2613481398722749
          powers: {beta: 3, rudder: 1}
        - coefficient: 0.31275302951600453
          powers: {beta: 5, rudder: 1}
        - coefficient: -254.11192004512
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 120.7492458487597
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 0.2696704213369863
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.5175174767227597
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -0.6671043325002904
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 0.06046253830601566
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.16983801206770516
          powers: {beta: 3, rudder: 1}
        - coefficient: -2.9816436981309042
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 1.676580754267866
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 0.15598768230573298
          powers: {beta: 5, rudder: 1}
        - coefficient: -2.332895891726489
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 27.653052696687027
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -128.68393014946693
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 1039.8564553986114
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 547.5758506333182
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -1766.4157388914302
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: 0.18978085613184467
          powers: {beta: 1, rudder: 1}
        - coefficient: -0.03408693495435647
          powers: {beta: 5, rudder: 1}
        - coefficient: 6065.827674578189
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -8567.354199910398
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -792.9258858833516
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -55.20890329475984
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -68.48208139066014
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 0.0013371921583250218
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -0.36077735473946126
          powers: {beta: 3, rudder: 1}
        - coefficient: 179.31012667571446
          powers: {alpha: 2, beta: 3, rudder: 1}
      - - coefficient: 1.0149600874788047
          powers: {beta: 3, rudder: 1}
        - coefficient: -264.58661702160174
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 47.38825388807049
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -7.2865792820369055
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -57.378903142275874
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -1.6330786308346081
          powers: {beta: 5, rudder: 1}
        - coefficient: -182.26614766678725
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: 88.83916687870725
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 26.745343268478408
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -73.23336899943776
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 1476.348038483301
          powers: {alpha: 3, beta: 5, rudder: 1}
      - - coefficient: 15.907647723514282
          powers: {beta: 3, rudder: 1}
        - coefficient: -135.29749066703772
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: -2.5486095905135397
          powers: {beta: 1, rudder: 1}
        - coefficient: -18.62450249695013
          powers: {beta: 5, rudder: 1}
        - coefficient: -21.776798213344843
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 121.30591377360007
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -104.17395664138168
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -3.245361188246446
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 18.540227418605085
          powers: {alpha: 2, beta: 3, rudder: 1}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 150.41027387958235
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -0.0397186353868537
          powers: {p_hat: 1}
        - coefficient: -19.78327541085949
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -95.73408427731277
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -0.600039676638165
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -4.961777562313754
          powers: {p_hat: 3}
        - coefficient: -18.582674375573678
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 3514.0644354380192
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 401.6263993867351
          powers: {p_hat: 5}
        - coefficient: -11.002910287037952
          powers: {alpha: 1, p_hat: 4}
        - coefficient: -201.7529719291304
          powers: {alpha: 2, p_hat: 4}
      - - coefficient: 0.37946166587304325
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -422.0794739909998
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -26.680367270227183
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 0.07382650302163368
          powers: {p_hat: 1}
        - coefficient: -2.7800023226230004
          powers: {p_hat: 3}
        - coefficient: 63233.18256343759
          powers: {alpha: 2, p_hat: 5}
        - coefficient: 152.47660157267867
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 189230.20089384273
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 6.407148528955331
          powers: {p_hat: 4}
        - coefficient: 13.99929218183855
          powers: {alpha: 2, p_hat: 4}
      - - coefficient: 0.018002676915863016
          powers: {p_hat: 1}
        - coefficient: 15.843820809223377
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 21.099361405035186
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 26881.410203209747
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 0.5625667854247188
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 12.995309336865795
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -5.505724737510766
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -805288.4996434308
          powers: {alpha: 3, p_hat: 5}
        - coefficient: -95492.45254254978
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -19.182392784999475
          powers: {alpha: 1, p_hat: 4}
      - - coefficient: 1.920163292148547
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 17392.5701848134
          powers: {p_hat: 7}
        - coefficient: -8.021411132770208
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 168.51543178031693
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -81.44461132593544
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -11511.493767199841
          powers: {alpha: 1, p_hat: 5}
        - coefficient: -46.06588643058164
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 0.2982051850095663
          powers: {p_hat: 2}
        - coefficient: 8.05498817520376
          powers: {p_hat: 3}
        - coefficient: -759.536450235388
          powers: {p_hat: 5}
      - - coefficient: -1.861842323699681
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 93.00293645012317
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 5.915776690056609
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 23.662737590302413
          powers: {p_hat: 3}
        - coefficient: -1168023.4900148523
          powers: {alpha: 3, p_hat: 5}
        - coefficient: -24.86411774464923
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -0.27952817299467414
          powers: {p_hat: 2}
        - coefficient: -0.05676176635353931
          powers: {p_hat: 1}
        - coefficient: -1558.4395009099087
          powers: {p_hat: 5}
        - coefficient: 122.68724254185643
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -0.244986218735032
          powers: {p_hat: 1}
        - coefficient: 3.8911879704073327
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 71.82161287013035
          powers: {p_hat: 3}
        - coefficient: -7937.4117742421095
          powers: {p_hat: 5}
        - coefficient: 1.0030593398514345
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 1.4896282501849545
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 0.27036072225868774
          powers: {p_hat: 2}
        - coefficient: -560.772661621181
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -145.15198303629458
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 287545.30321910995
          powers: {p_hat: 7}
      - - coefficient: -4.118301885372885
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 0.2680002586197066
          powers: {p_hat: 2}
        - coefficient: 725.5647521827738
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 1.3113484607583954
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 15938.708778516211
          powers: {alpha: 3, p_hat: 3}
        - coefficient: -84.77731060942867
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -2314183.195984378
          powers: {alpha: 3, p_hat: 5}
      - - coefficient: -0.05998022047359641
          powers: {p_hat: 1}
        - coefficient: -0.7957903470480158
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 34923.079592157395
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 3.412215632615333
          powers: {p_hat: 3}
        - coefficient: -6.1153794059942035
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 632.1083022658459
          powers: {alpha: 1, p_hat: 4}
        - coefficient: 1105.3314282070992
          powers: {p_hat: 6}
        - coefficient: -1.9416570031929714
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: -0.1857049397652075
          powers: {p_hat: 1}
        - coefficient: -68.47313026784288
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 92.28007467799765
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 13.074754882042551
          powers: {p_hat: 3}
        - coefficient: 1.5615531550564379
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 0.4846270538075187
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 58.050599103571884
          powers: {alpha: 1, p_hat: 4}
        - coefficient: -0.7764387137901835
          powers: {p_hat: 2}
        - coefficient: 81.5440545448816
          powers: {p_hat: 4}
        - coefficient: -5421395.82916468
          powers: {alpha: 2, p_hat: 7}
      - - coefficient: 0.6999559372882962
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -737.470362791491
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 146446.72190631242
          powers: {alpha: 2, p_hat: 4}
        - coefficient: -7932804.211390755
          powers: {alpha: 2, p_hat: 6}
        - coefficient: -1183.6196775278372
          powers: {p_hat: 5}
        - coefficient: -0.15185121277257774
          powers: {p_hat: 1}
        - coefficient: 8.45926405752725
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -344.60734475293617
          powers: {alpha: 1, p_hat: 4}
        - coefficient: 1627.5676339006638
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 33.160080473415455
          powers: {p_hat: 3}
      - - coefficient: 44.15362060435231
          powers: {p_hat: 3}
        - coefficient: 2.752574695047535
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 20472.34701859205
          powers: {p_hat: 6}
        - coefficient: 2551.1483397784264
          powers: {alpha: 1, p_hat: 4}
        - coefficient: -1502.5891670821127
          powers: {p_hat: 5}
        - coefficient: -165.06866515917235
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 0.13275355405151262
          powers: {p_hat: 1}
        - coefficient: -6.175341166860546
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 47467.896908282666
          powers: {alpha: 2, p_hat: 4}
        - coefficient: 86915.07053853155
          powers: {alpha: 3, p_hat: 4}
      - - coefficient: 0.10239875688933842
          powers: {p_hat: 1}
        - coefficient: 17135.959456142984
          powers: {p_hat: 6}
        - coefficient: 47.45060825338851
          powers: {p_hat: 3}
        - coefficient: -70.08469655055447
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -2.222005088873734
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -10710.496335580761
          powers: {alpha: 1, p_hat: 4}
        - coefficient: 57.25024312796247
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 12.327739872809273
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -1966.5227253386684
          powers: {p_hat: 5}
        - coefficient: -9809074.861851314
          powers: {alpha: 2, p_hat: 6}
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
        0.5585053606381855, 0.7330382858376184, 0.8377580409572782, 0.9424777960769379, 1.064650843716541,
        1.1868238913561442, 1.3264502315156905, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: -0.36919186118588626
          powers: {r_hat: 1}
        - coefficient: 29.301104353421092
          powers: {r_hat: 3}
        - coefficient: -83.590671658568
          powers: {r_hat: 4}
        - coefficient: -11.175334392277977
          powers: {alpha: 1, r_hat: 3}
      - - coefficient: -0.38556803254299565
          powers: {r_hat: 1}
        - coefficient: 25.952804556190532
          powers: {r_hat: 3}
        - coefficient: -86.57027606619506
          powers: {r_hat: 4}
        - coefficient: -42.58313865245315
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 72101.4961505863
          powers: {alpha: 3, r_hat: 4}
        - coefficient: 461292.52157099504
          powers: {alpha: 2, r_hat: 6}
        - coefficient: -14.218072127067416
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -4953985.784776378
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: -0.40831441353532266
          powers: {r_hat: 1}
        - coefficient: 20.9867530003802
          powers: {r_hat: 3}
        - coefficient: -190.0203392212811
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -62.149847602019804
          powers: {r_hat: 4}
        - coefficient: 944.1736288405443
          powers: {alpha: 1, r_hat: 4}
        - coefficient: 1620.3171565589555
          powers: {r_hat: 6}
        - coefficient: -0.7483534952887768
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -9524.597104289549
          powers: {alpha: 3, r_hat: 4}
        - coefficient: 157.65126903496446
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 10501.117171143489
          powers: {alpha: 1, r_hat: 5}
      - - coefficient: -0.4377976679338296
          powers: {r_hat: 1}
        - coefficient: 15.29468649531017
          powers: {r_hat: 3}
        - coefficient: 1.740865195058436
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -2202.9544846031185
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 83472.84566522928
          powers: {alpha: 3, r_hat: 4}
        - coefficient: -5104.168875009423
          powers: {alpha: 2, r_hat: 4}
        - coefficient: 0.2836107665733827
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.3268647140659937
          powers: {r_hat: 1}
        - coefficient: 47.39586515611512
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 683.6772292295238
          powers: {r_hat: 5}
        - coefficient: -739.3984514428786
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 2474.302629837367
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -241.43451242314282
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: -0.1803508330255255
          powers: {r_hat: 1}
        - coefficient: 1481.3291971945443
          powers: {r_hat: 5}
        - coefficient: -149.03361493142006
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -19.341005979767708
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 703324.859426929
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 28676.477515963692
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 2.8344618417974927
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -375.92075612153167
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -44927063.023241535
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -15.656421288823022
          powers: {r_hat: 3}
      - - coefficient: -0.39686252794784305
          powers: {r_hat: 1}
        - coefficient: 24.067159116947167
          powers: {r_hat: 3}
        - coefficient: -6.37278887103735
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 1444.2618056550607
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 814.8386613875018
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 15.949208464482114
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -25591.781610977858
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -4648991.262814607
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -0.11236159479401892
          powers: {r_hat: 2}
        - coefficient: 0.4680178759349769
          powers: {alpha: 1, r_hat: 2}
      - - coefficient: -0.7880996600340655
          powers: {r_hat: 1}
        - coefficient: 77.71482689412505
          powers: {r_hat: 3}
        - coefficient: 15.766733393753421
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 537.0361572174548
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -1.610752175866259
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -0.30520701913361714
          powers: {r_hat: 2}
        - coefficient: -2115.396410336498
          powers: {r_hat: 5}
        - coefficient: -1091.6185508268884
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -74892.86020989057
          powers: {alpha: 1, r_hat: 5}
        - coefficient: 3031642.166991848
          powers: {alpha: 1, r_hat: 7}
      - - coefficient: -0.6539327774644341
          powers: {r_hat: 1}
        - coefficient: 109.59700538395767
          powers: {r_hat: 3}
        - coefficient: 1.9985605097391697
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -118707.56703453665
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -9838.227814787988
          powers: {r_hat: 5}
        - coefficient: -0.26823633749450765
          powers: {r_hat: 2}
        - coefficient: 302980.7227587271
          powers: {r_hat: 7}
        - coefficient: 4902884.235042011
          powers: {alpha: 1, r_hat: 7}
        - coefficient: 494.8958063061897
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 3.225285120901497
          powers: {alpha: 1, r_hat: 2}
      - - coefficient: -0.427686584899222
          powers: {r_hat: 1}
        - coefficient: 0.36618849612995225
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -3296.183846571474
          powers: {alpha: 1, r_hat: 5}
        - coefficient: 897518.046417543
          powers: {r_hat: 7}
        - coefficient: 165.67217073696608
          powers: {r_hat: 3}
        - coefficient: -23721.416986315908
          powers: {r_hat: 5}
        - coefficient: -23.328330224298274
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 209077.9038969921
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -22.10443019554883
          powers: {alpha: 2, r_hat: 2}
        - coefficient: 0.9294476331691661
          powers: {alpha: 1, r_hat: 2}
      - - coefficient: -0.4334968373653399
          powers: {r_hat: 1}
        - coefficient: 927300.5945620018
          powers: {r_hat: 7}
        - coefficient: 168.67863404152232
          powers: {r_hat: 3}
        - coefficient: -24281.538746750157
          powers: {r_hat: 5}
        - coefficient: -83.6768867456832
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 9.08512657959917
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 764822.4274946308
          powers: {alpha: 3, r_hat: 5}
        - coefficient: -81206.15599948376
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -0.1298878303389707
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 98982.71791651881
          powers: {alpha: 1, r_hat: 7}
      - - coefficient: -0.43070196946925293
          powers: {r_hat: 1}
        - coefficient: 924379.0963638744
          powers: {r_hat: 7}
        - coefficient: 168.3270985149112
          powers: {r_hat: 3}
        - coefficient: -24241.556056745583
          powers: {r_hat: 5}
        - coefficient: -0.07023498788530437
          powers: {r_hat: 2}
        - coefficient: 14.482521570849393
          powers: {r_hat: 4}
        - coefficient: -713.9424508535218
          powers: {r_hat: 6}
        - coefficient: 136.88235426572416
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -1.0786465555814755
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -3392.0433350837557
          powers: {alpha: 2, r_hat: 5}
      - - coefficient: -0.43261380713698205
          powers: {r_hat: 1}
        - coefficient: 925596.6081538149
          powers: {r_hat: 7}
        - coefficient: 168.5850277311303
          powers: {r_hat: 3}
        - coefficient: -24260.31948080651
          powers: {r_hat: 5}
        - coefficient: -0.06153747415795248
          powers: {r_hat: 2}
        - coefficient: 12.689086125900722
          powers: {r_hat: 4}
        - coefficient: -625.5317704431167
          powers: {r_hat: 6}
        - coefficient: -0.0664413990632182
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 7.5921983756348475
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 17.912242388257866
          powers: {alpha: 2, r_hat: 3}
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
