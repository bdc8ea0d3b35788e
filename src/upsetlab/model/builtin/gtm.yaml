# NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF (surface increments as ramps between the table breakpoints, compact blend weights), alpha -5..85 deg, beta +-45 deg
#
# GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py gtm   (about 22 s)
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
#   Cn.rudder 3.5; piece caps: Cn.aileron 12, Cn.rudder 12, CY.rudder 12
# Validity box (rad; rates non-dimensional): alpha [-0.08727, 1.484], beta [-0.7854, 0.7854], p_hat [-0.107, 0.107], q_hat [-0.0075, 0.0075], r_hat [-0.112, 0.112], elevator [-0.5236, 0.3491], aileron [-0.3491, 0.3491], rudder [-0.5236, 0.5236]
# Fit error of each coefficient vs the tables on 20,000 random points of the box
# (every input varied; rms error, % of the rms coefficient), terms, and conditioning
# (max sum|terms| / rms coefficient):
#   CX: 7.60 %, 651 terms, cond 375  (static:b140, elevator-30:b68, elevator-20:b69, elevator-10:b37, elevator+10:b17, elevator+20:p5, aileron+-10:b70, aileron+-20:b66, rudder+-10:b49, rudder+-30:b49, q_hat:b81)
#   CY: 4.26 %, 460 terms, cond 6227  (static:b41, aileron+-10:b122, aileron+-20:b127, rudder+-10:b59, rudder+-30:p37, p_hat:b33, r_hat:b41)
#   CZ: 1.19 %, 767 terms, cond 5823  (static:b132, elevator-30:b89, elevator-20:b84, elevator-10:p22, elevator+10:p30, elevator+20:p9, aileron+-10:b158, aileron+-20:b124, rudder+-10:p47, rudder+-30:b27, q_hat:b45)
#   Cl: 5.69 %, 453 terms, cond 77674  (static:b73, aileron+-10:b132, aileron+-20:p47, rudder+-10:p22, rudder+-30:p26, p_hat:b77, r_hat:b76)
#   Cm: 2.75 %, 1102 terms, cond 18183  (static:b140, elevator-30:b100, elevator-20:b100, elevator-10:b98, elevator+10:b98, elevator+20:b89, aileron+-10:b188, aileron+-20:b174, rudder+-10:p48, rudder+-30:p27, q_hat:b40)
#   Cn: 6.38 %, 645 terms, cond 182169  (static:b107, aileron+-10:b137, aileron+-20:b132, rudder+-10:p46, rudder+-30:p47, p_hat:b91, r_hat:b85)
# Damage increments (fraction parameter damage.<name>), identified over alpha -5..30 deg, beta +-15 deg (inputs held there); rms error of each
# case's total increment there, % of the rms coefficient (its share):
#   rudder: CX 2.95 (16.5), CY 5.58 (43.3), CZ 0.98 (1.0), Cl 2.60 (20.4), Cm 1.46 (4.5), Cn 3.07 (80.7)
#   vertical_tail: CX 2.61 (21.6), CY 2.33 (62.4), CZ 1.38 (1.4), Cl 2.38 (31.8), Cm 1.85 (5.6), Cn 3.36 (119.9)
#   left_outboard_flap: CX 2.85 (12.8), CY 1.52 (2.4), CZ 1.43 (5.8), Cl 2.13 (35.8), Cm 1.41 (5.8), Cn 1.74 (4.4)
#   left_wingtip: CX 5.15 (19.3), CY 2.00 (5.8), CZ 1.44 (6.0), Cl 3.39 (60.5), Cm 2.20 (9.3), Cn 2.02 (3.2)
#   left_elevator: CX 14.92 (22.0), CY 1.09 (1.6), CZ 1.85 (5.7), Cl 1.42 (3.6), Cm 2.04 (37.7), Cn 1.29 (4.2)
#   left_stabilizer: CX 4.47 (17.4), CY 1.17 (2.7), CZ 1.99 (9.0), Cl 1.46 (13.0), Cm 2.11 (57.9), Cn 1.55 (7.0)
#   (842 terms in all damage increments)
# Trims vs the tables (39 of 40 cases trimmed on both, level/climb/turn 52-120 ft/s): max |d alpha| 0.58 deg, thrust 6.8 %,
#   elevator 2.20 deg; eigenvalue error |dl|/(|l|+0.05) median 4.1 %, 90th percentile 15.4 %.
# Level branch in V from 100 ft/s (tables / model): thrust limit 73.08 / 73.28 ft/s; end 50.94 / 49.67 ft/s
# Total 4078 terms. Mass, geometry, effectors and engines as in the reference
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
      - - coefficient: -0.017587507685272747
          powers: {}
        - coefficient: 0.05155354469483211
          powers: {beta: 2}
        - coefficient: 41.440366182044116
          powers: {alpha: 3}
        - coefficient: -3.783397860406816
          powers: {alpha: 2}
        - coefficient: 0.38850637909010427
          powers: {alpha: 1, beta: 2}
        - coefficient: -2.7571017042533446
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.06848910950957027
          powers: {alpha: 1}
      - - coefficient: -0.02285780506816671
          powers: {}
        - coefficient: 0.1061077714797081
          powers: {beta: 2}
        - coefficient: 0.2656147802421347
          powers: {alpha: 1}
        - coefficient: 2.623284558616535
          powers: {alpha: 2}
        - coefficient: -4.424490798618007
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.5724440268943346
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.05486930832285965
          powers: {beta: 4}
        - coefficient: -12.248020234142107
          powers: {alpha: 3, beta: 4}
        - coefficient: 0.6038984422703471
          powers: {alpha: 2, beta: 4}
        - coefficient: 0.88021300513823
          powers: {alpha: 1, beta: 4}
        - coefficient: 7.029126679551183
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.014225357854594861
          powers: {alpha: 2, beta: 1}
        - coefficient: -0.23594070889915317
          powers: {alpha: 3, beta: 1}
        - coefficient: -22.80050461153234
          powers: {alpha: 3}
      - - coefficient: 0.4902732012192013
          powers: {alpha: 1}
        - coefficient: 0.05501134781363022
          powers: {beta: 2}
        - coefficient: 13.0225698500383
          powers: {alpha: 2}
        - coefficient: -0.9150014933624688
          powers: {alpha: 1, beta: 2}
        - coefficient: 150.9000515712084
          powers: {alpha: 3}
        - coefficient: 7.0100702586202965
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.0004014173439043752
          powers: {}
        - coefficient: -0.032887677637983365
          powers: {beta: 4}
        - coefficient: 0.0023819021530467705
          powers: {beta: 1}
        - coefficient: 0.05832586830260332
          powers: {alpha: 1, beta: 1}
        - coefficient: -6.840385079266777
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.7310898565915125
          powers: {alpha: 3, beta: 1}
        - coefficient: -276.02082941645267
          powers: {alpha: 3, beta: 2}
        - coefficient: 614.1237087119575
          powers: {alpha: 3, beta: 4}
      - - coefficient: 0.028768865048033842
          powers: {}
        - coefficient: 0.849549214958503
          powers: {alpha: 1}
        - coefficient: -1.6706666166615898
          powers: {alpha: 1, beta: 2}
        - coefficient: -15.428263528179535
          powers: {alpha: 2}
        - coefficient: 0.00375353755503717
          powers: {beta: 1}
        - coefficient: -0.027198582338331143
          powers: {beta: 4}
        - coefficient: -27.50271551663247
          powers: {alpha: 2, beta: 3}
        - coefficient: -1071.1664066450928
          powers: {alpha: 3}
        - coefficient: 0.21129261132947585
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.42111914369886616
          powers: {alpha: 1, beta: 3}
        - coefficient: 10.445111431019235
          powers: {alpha: 2, beta: 1}
        - coefficient: 1104.6733322488112
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.613656570623705
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.01294531596005066
          powers: {beta: 2}
      - - coefficient: 0.06196240487960069
          powers: {}
        - coefficient: 0.5941534314279315
          powers: {alpha: 1}
        - coefficient: -19.52339922238087
          powers: {alpha: 2}
        - coefficient: -0.04811296649103572
          powers: {beta: 2}
        - coefficient: -391.86908715583553
          powers: {alpha: 3}
        - coefficient: -10.130504349287827
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.6319120580769146
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.01398179282850886
          powers: {beta: 1}
        - coefficient: -0.02237123826405455
          powers: {beta: 3}
        - coefficient: 0.45072472404674835
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.9001862750557702
          powers: {alpha: 1, beta: 3}
        - coefficient: 48.82752973872215
          powers: {alpha: 2, beta: 4}
        - coefficient: 1065.7810148495996
          powers: {alpha: 3, beta: 2}
        - coefficient: -259.806847088105
          powers: {alpha: 3, beta: 1}
      - - coefficient: 0.050142018203902565
          powers: {}
        - coefficient: -0.8718429493485034
          powers: {alpha: 1}
        - coefficient: 35.22439630631762
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.02634254774841011
          powers: {beta: 4}
        - coefficient: -4.470191304887846
          powers: {alpha: 2}
        - coefficient: 319.1359976215367
          powers: {alpha: 3}
        - coefficient: 1.2717258554148227
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.027965409398817184
          powers: {beta: 1}
        - coefficient: -0.0500790094880347
          powers: {beta: 3}
        - coefficient: -5.612296140014781
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.2042848062898846
          powers: {alpha: 1, beta: 1}
        - coefficient: -2539.689910543909
          powers: {alpha: 3, beta: 6}
        - coefficient: -0.017917498352394205
          powers: {beta: 2}
        - coefficient: -24.419772920797765
          powers: {alpha: 2, beta: 1}
      - - coefficient: 0.02321924014337519
          powers: {}
        - coefficient: -0.58117617899984
          powers: {alpha: 1}
        - coefficient: 1.3322576090792055
          powers: {alpha: 1, beta: 2}
        - coefficient: 4.069195218268801
          powers: {alpha: 2}
        - coefficient: -1.0439439032721154
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.04843388871625123
          powers: {beta: 2}
        - coefficient: -0.07956538913675526
          powers: {beta: 4}
        - coefficient: -0.14250008700648065
          powers: {alpha: 1, beta: 1}
        - coefficient: 6.295107263422819
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.272546443149775
          powers: {alpha: 1, beta: 5}
      - - coefficient: 0.12278690472828122
          powers: {beta: 2}
        - coefficient: -0.3792281954765438
          powers: {alpha: 1}
        - coefficient: 0.004477827656031509
          powers: {}
        - coefficient: -0.16051411263356213
          powers: {beta: 4}
        - coefficient: 0.782628292629238
          powers: {alpha: 1, beta: 2}
        - coefficient: 3.855824212457713
          powers: {alpha: 2}
      - - coefficient: 0.14333115544507002
          powers: {beta: 2}
        - coefficient: -0.06431445107393244
          powers: {alpha: 1}
        - coefficient: -0.008232073841228585
          powers: {}
        - coefficient: 1.2362110348707402
          powers: {alpha: 2}
        - coefficient: -0.14682355641051514
          powers: {beta: 4}
        - coefficient: -4.001997534269564
          powers: {alpha: 3}
        - coefficient: 0.7713533023424501
          powers: {alpha: 1, beta: 6}
        - coefficient: -4.8536328727823514
          powers: {alpha: 2, beta: 2}
      - - coefficient: 0.09376592640197974
          powers: {beta: 2}
        - coefficient: -0.007037593279724542
          powers: {}
        - coefficient: -0.05498001958076755
          powers: {beta: 4}
        - coefficient: 0.04517099701091729
          powers: {alpha: 1}
        - coefficient: -0.6947678485033815
          powers: {alpha: 1, beta: 2}
        - coefficient: 1.1634928428548579
          powers: {alpha: 1, beta: 4}
      - - coefficient: 0.06975333238998613
          powers: {beta: 2}
        - coefficient: -0.004353332184925086
          powers: {}
        - coefficient: 0.014464398038644844
          powers: {alpha: 1}
        - coefficient: -0.11258867527966407
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.02444847544709919
          powers: {beta: 4}
      - - coefficient: 0.4321444130718651
          powers: {alpha: 3}
        - coefficient: 0.0841792048635933
          powers: {beta: 2}
        - coefficient: 0.001232133348222522
          powers: {}
        - coefficient: 0.04986212800250119
          powers: {alpha: 1}
        - coefficient: 0.20185180020925433
          powers: {alpha: 2}
        - coefficient: -0.12135927256878482
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.09106167692145749
          powers: {beta: 4}
      - - coefficient: 0.029450566022081688
          powers: {}
        - coefficient: 0.1772114170754829
          powers: {alpha: 1}
        - coefficient: -0.3808451749064564
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.05202803460279899
          powers: {alpha: 2}
        - coefficient: -0.438813889160847
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.4770013051444814
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.723554001513811
          powers: {alpha: 3}
        - coefficient: 0.027707703422305805
          powers: {beta: 2}
        - coefficient: -0.03246278790136638
          powers: {beta: 4}
      - - coefficient: 0.07010575243076039
          powers: {}
        - coefficient: 0.18393503655113044
          powers: {alpha: 1}
        - coefficient: -0.028556476237085345
          powers: {beta: 2}
        - coefficient: -0.19496901178850864
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.25734059076245225
          powers: {alpha: 2}
        - coefficient: -0.25452977688183753
          powers: {alpha: 3}
        - coefficient: 0.08199382038443526
          powers: {alpha: 1, beta: 4}
      - - coefficient: 0.12414106497709615
          powers: {}
        - coefficient: 0.24205554730198822
          powers: {alpha: 1}
        - coefficient: -0.0937805485682856
          powers: {beta: 2}
        - coefficient: -0.20055789031496113
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.03322527497203025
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
      - - coefficient: 0.08206040377374091
          powers: {elevator: 1}
        - coefficient: -0.010483961267349929
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.10504620651113473
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.506969434061799
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 0.0818429996451326
          powers: {elevator: 1}
        - coefficient: 0.4693971784536136
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1.642663190548112
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.01412155145868885
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.1786832180504396
          powers: {beta: 6, elevator: 1}
        - coefficient: -2.65786038177526
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: 0.05147788033497633
          powers: {elevator: 1}
        - coefficient: -0.387790938945073
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.5900043355109825
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 70.15847589601799
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.17193404476479157
          powers: {beta: 6, elevator: 1}
        - coefficient: 0.3583360894644241
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: 0.04408873716219302
          powers: {elevator: 1}
        - coefficient: -2.248501912108142
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.07957225903178285
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.15938688613228705
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.06104215689670654
          powers: {elevator: 1}
        - coefficient: -0.6981758809009834
          powers: {beta: 6, elevator: 1}
        - coefficient: -3.463711470027153
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1.3522302960528927
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 0.06443938104051589
          powers: {elevator: 1}
        - coefficient: -1.0734946140478132
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.7130670891929554
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.1564776262956697
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.045846896135033614
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.09995641234740775
          powers: {beta: 3, elevator: 1}
      - - coefficient: 0.07992655725470862
          powers: {elevator: 1}
        - coefficient: 0.18790171687688134
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.6504534639913624
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.02723992390908532
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.04395352041736838
          powers: {beta: 1, elevator: 1}
        - coefficient: -0.09528677958648267
          powers: {beta: 3, elevator: 1}
        - coefficient: 5.571259941680674
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.2829241548744388
          powers: {beta: 4, elevator: 1}
      - - coefficient: 1.373962288444907
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.09179602487403114
          powers: {elevator: 1}
        - coefficient: -5.687747505101754
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.11819321321917269
          powers: {alpha: 1, elevator: 1}
        - coefficient: -102.98932575257417
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.09875476708252691
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 0.21050625605324885
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.5124756657706955
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.285063947246946
          powers: {beta: 4, elevator: 1}
        - coefficient: 234.82258735590213
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -0.1894689676993837
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.100615961509231
          powers: {elevator: 1}
        - coefficient: 0.49324636040404535
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.277948103528679
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.7409240358801026
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.5997981170961559
          powers: {alpha: 3, elevator: 1}
        - coefficient: -3.029629094688926
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.6713286263523807
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.9206971743329142
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.04758083429815503
          powers: {beta: 5, elevator: 1}
      - - coefficient: 0.5666973428526457
          powers: {elevator: 1}
        - coefficient: -0.34396701168135163
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 2.040176822245661
          powers: {alpha: 1, elevator: 1}
        - coefficient: -28.712179626748902
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.8307071551428022
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.3726532963038074
          powers: {beta: 4, elevator: 1}
        - coefficient: 14.649520625927948
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.18099041464462406
          powers: {beta: 5, elevator: 1}
        - coefficient: 123.46654182425615
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 1.0206975544919676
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
      - - coefficient: -0.03412608692057491
          powers: {elevator: 1}
        - coefficient: -0.2580326401540928
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.3204920221208356
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.6188003812754718
          powers: {beta: 6, elevator: 1}
        - coefficient: -7.1284336733911475
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.05596867352494636
          powers: {elevator: 1}
        - coefficient: -3.303992267636463
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1.4029591648154964
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.2616125694580708
          powers: {beta: 6, elevator: 1}
        - coefficient: -8.616274595060403
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: -0.03713191341725403
          powers: {elevator: 1}
        - coefficient: 0.19506975071675034
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.1545039200862925
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -82.02050009486265
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.0751261950262667
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 10.85121310683029
          powers: {alpha: 2, elevator: 1}
        - coefficient: -49.01157744336544
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 6.155764131741899
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.02639219411725844
          powers: {elevator: 1}
        - coefficient: -0.5006981259774104
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.11972203615549416
          powers: {beta: 2, elevator: 1}
        - coefficient: -33.09646250264938
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.08455284121446513
          powers: {elevator: 1}
        - coefficient: 0.9705374859088334
          powers: {beta: 4, elevator: 1}
        - coefficient: 7.726834399245467
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.044962517558190356
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.3559487184756795
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.09232081847459017
          powers: {elevator: 1}
        - coefficient: 1.8355177864851029
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.229416467295808
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.33677983259641603
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.20869295293171167
          powers: {beta: 2, elevator: 1}
      - - coefficient: -2.136188963084538
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.11740150163818308
          powers: {elevator: 1}
        - coefficient: 7.75728501478838
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -3.87169432173577
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.011868951819157
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.4237089221096689
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.4178728490170794
          powers: {alpha: 2, elevator: 1}
      - - coefficient: 0.034528381087437554
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.11579643441322396
          powers: {elevator: 1}
        - coefficient: -0.11123185689332762
          powers: {alpha: 1, elevator: 1}
        - coefficient: -13.123123516816293
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.6710663031251858
          powers: {alpha: 2, elevator: 1}
        - coefficient: 4.948040916643311
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.0252165444225476
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.641257697836713
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 10.273879233597205
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 85.96372679645211
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -50.98158727713289
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -0.18130027697571346
          powers: {elevator: 1}
        - coefficient: -1.3029259507580366
          powers: {alpha: 1, elevator: 1}
        - coefficient: -7.254712453195253
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.06457561046043447
          powers: {beta: 5, elevator: 1}
        - coefficient: -15.119622041698175
          powers: {alpha: 3, elevator: 1}
        - coefficient: 6.060320821786607
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.5903924653482315
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -1.1505635327108927
          powers: {beta: 2, elevator: 1}
        - coefficient: 31.02612287611716
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: 47.48132668602588
          powers: {alpha: 3, elevator: 1}
        - coefficient: -1.2559616147451427
          powers: {elevator: 1}
        - coefficient: -4.540212386665633
          powers: {alpha: 1, elevator: 1}
        - coefficient: 4.268481534560957
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.228702866991322
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 4.592247270124167
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.7541125231394111
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.33120742956759364
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.4834144708846182
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.3143877926298432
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
        - coefficient: 0.5075989618478969
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.32005713072314895
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.024820995886252004
          powers: {elevator: 1}
      - - coefficient: 0.15673347058100076
          powers: {alpha: 1, elevator: 1}
      - - coefficient: 0.044343008146770085
          powers: {elevator: 1}
        - coefficient: -0.20993124148261422
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.3774963701562393
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.2369287426154507
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: 0.09985514318075982
          powers: {elevator: 1}
        - coefficient: -0.49250431026466085
          powers: {beta: 2, elevator: 1}
        - coefficient: -8.769654880696505
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.10888276415692366
          powers: {elevator: 1}
        - coefficient: -0.6674622083153823
          powers: {beta: 2, elevator: 1}
        - coefficient: -7.697203081479872
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.11902109435476722
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.10320021200883471
          powers: {elevator: 1}
        - coefficient: -1.642808126481484
          powers: {beta: 4, elevator: 1}
        - coefficient: -4.196635846222911
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 0.17092976898851178
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.10460321085556144
          powers: {elevator: 1}
        - coefficient: -2.3294878830848655
          powers: {beta: 4, elevator: 1}
        - coefficient: -5.586772560604986
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.21701904909743439
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.17367798681531463
          powers: {elevator: 1}
        - coefficient: 0.8299699449466842
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.6733707277916383
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.845081395880387
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.4660887625357564
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 9.857137464168682
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.36961177765704917
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.858100942796589
          powers: {elevator: 1}
        - coefficient: 3.3832653861576434
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.0689920518167493
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.2589772982599077
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.4083061546753863
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.9697435161579184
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
      - - coefficient: 0.055511379538653975
          powers: {elevator: 1}
      - - coefficient: 0.06097524338157335
          powers: {elevator: 1}
      - - coefficient: 0.053064228112463356
          powers: {elevator: 1}
      - - coefficient: 0.04093435749452264
          powers: {elevator: 1}
      - - coefficient: 0.06428234020877495
          powers: {elevator: 1}
      - - coefficient: 0.05017973100937637
          powers: {elevator: 1}
        - coefficient: 0.8841634291417195
          powers: {beta: 6, elevator: 1}
      - - coefficient: 0.04518265790093714
          powers: {elevator: 1}
        - coefficient: 0.5135774454913905
          powers: {beta: 4, elevator: 1}
      - - coefficient: 0.428800774656041
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.254931014328415
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.021992971063344913
          powers: {elevator: 1}
      - - coefficient: -1.0286306785184458
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.36639117013484246
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.339288474404778
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.0389783772633296
          powers: {elevator: 1}
        - coefficient: 0.14191383228476875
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
      - - coefficient: 0.2518527752014073
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.20240618718289294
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
      - - coefficient: 9.181936435875098
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.06786413631084441
          powers: {aileron: 1}
        - coefficient: -59.23475509867213
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.7122937106445965
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.05813234178980078
          powers: {aileron: 1}
        - coefficient: -0.8493970463948869
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.02281437618600621
          powers: {aileron: 1}
      - - coefficient: 0.02299087773634767
          powers: {aileron: 1}
      - - coefficient: 1.2864132706400866
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.046114044500600325
          powers: {aileron: 1}
      - - coefficient: 110.01379436596793
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 258.5480516678766
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -20.93542081144167
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.2149704852079934
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.26464808005893375
          powers: {alpha: 1, aileron: 1}
        - coefficient: 47.55986258815049
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 31.139634480339392
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.2578135211554913
          powers: {beta: 2, aileron: 1}
        - coefficient: -186.61722271784407
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.2512382117849405
          powers: {alpha: 1, aileron: 1}
        - coefficient: -6.023720241761663
          powers: {alpha: 2, aileron: 1}
        - coefficient: 77.31018236587664
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.885219824655219
          powers: {beta: 4, aileron: 1}
        - coefficient: -169.6798652996307
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 475.1641360326096
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -40.06168998395675
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.5161500726561598
          powers: {aileron: 1}
        - coefficient: -30.973217919152354
          powers: {alpha: 2, aileron: 1}
        - coefficient: -14.728201052527192
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -630.8272872932828
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -32.78154993060053
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 27.50733272291687
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -212.28516263527084
          powers: {alpha: 3, aileron: 1}
        - coefficient: 4.760477821791842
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
      - - coefficient: -9.181936435875098
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.06786413631084441
          powers: {aileron: 1}
        - coefficient: 59.23475509867213
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.7122937106445965
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.05813234178980078
          powers: {aileron: 1}
        - coefficient: 0.8493970463948869
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.02281437618600621
          powers: {aileron: 1}
      - - coefficient: -0.02299087773634767
          powers: {aileron: 1}
      - - coefficient: -1.2864132706400866
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.046114044500600325
          powers: {aileron: 1}
      - - coefficient: -110.01379436596793
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -258.5480516678766
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 20.93542081144167
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.2149704852079934
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.26464808005893375
          powers: {alpha: 1, aileron: 1}
        - coefficient: -47.55986258815049
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -31.139634480339392
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.2578135211554913
          powers: {beta: 2, aileron: 1}
        - coefficient: 186.61722271784407
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.2512382117849405
          powers: {alpha: 1, aileron: 1}
        - coefficient: 6.023720241761663
          powers: {alpha: 2, aileron: 1}
        - coefficient: -77.31018236587664
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.885219824655219
          powers: {beta: 4, aileron: 1}
        - coefficient: 169.6798652996307
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -475.1641360326096
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 40.06168998395675
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.5161500726561598
          powers: {aileron: 1}
        - coefficient: 30.973217919152354
          powers: {alpha: 2, aileron: 1}
        - coefficient: 14.728201052527192
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 630.8272872932828
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 32.78154993060053
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -27.50733272291687
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 212.28516263527084
          powers: {alpha: 3, aileron: 1}
        - coefficient: -4.760477821791842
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
      - - coefficient: -0.17625170398897722
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.19913470794756952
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
      - - coefficient: -2.4569289010691775
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.03809815164938505
          powers: {aileron: 1}
        - coefficient: -0.36541277454905574
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.02630056921085495
          powers: {aileron: 1}
        - coefficient: 0.4743252818709025
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.010885234547976077
          powers: {aileron: 1}
      - - coefficient: -0.01644715327437979
          powers: {aileron: 1}
      - - coefficient: -0.01889018444030032
          powers: {aileron: 1}
      - - coefficient: -0.04120352289257027
          powers: {aileron: 1}
      - - coefficient: 0.5222544049153148
          powers: {alpha: 2, aileron: 1}
        - coefficient: -721.107879765476
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -2.7259736155483116
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.30574314215650844
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1282.8693040768303
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -1.2996558587323668
          powers: {beta: 2, aileron: 1}
        - coefficient: 131.269292315928
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -6.41425018908014
          powers: {alpha: 2, aileron: 1}
        - coefficient: -869.1068344192737
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 24.74805995315952
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -202.0396432155921
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 641.320957219185
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.41060630748287946
          powers: {alpha: 1, aileron: 1}
        - coefficient: -17.526035373663866
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1.5227125056979618
          powers: {beta: 4, aileron: 1}
      - - coefficient: 5.511895298881844
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.09922601589162446
          powers: {aileron: 1}
        - coefficient: 147.2013275933961
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 46.71189434854041
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.11957820309586119
          powers: {alpha: 2, aileron: 1}
        - coefficient: -16.943949556451503
          powers: {beta: 6, aileron: 1}
        - coefficient: -36.908951959133674
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -122.78508975082967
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
      - - coefficient: 2.4569289010691775
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.03809815164938505
          powers: {aileron: 1}
        - coefficient: 0.36541277454905574
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.02630056921085495
          powers: {aileron: 1}
        - coefficient: -0.4743252818709025
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.010885234547976077
          powers: {aileron: 1}
      - - coefficient: 0.01644715327437979
          powers: {aileron: 1}
      - - coefficient: 0.01889018444030032
          powers: {aileron: 1}
      - - coefficient: 0.04120352289257027
          powers: {aileron: 1}
      - - coefficient: -0.5222544049153148
          powers: {alpha: 2, aileron: 1}
        - coefficient: 721.107879765476
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 2.7259736155483116
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.30574314215650844
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1282.8693040768303
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 1.2996558587323668
          powers: {beta: 2, aileron: 1}
        - coefficient: -131.269292315928
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 6.41425018908014
          powers: {alpha: 2, aileron: 1}
        - coefficient: 869.1068344192737
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -24.74805995315952
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 202.0396432155921
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -641.320957219185
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.41060630748287946
          powers: {alpha: 1, aileron: 1}
        - coefficient: 17.526035373663866
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1.5227125056979618
          powers: {beta: 4, aileron: 1}
      - - coefficient: -5.511895298881844
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.09922601589162446
          powers: {aileron: 1}
        - coefficient: -147.2013275933961
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -46.71189434854041
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.11957820309586119
          powers: {alpha: 2, aileron: 1}
        - coefficient: 16.943949556451503
          powers: {beta: 6, aileron: 1}
        - coefficient: 36.908951959133674
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 122.78508975082967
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
      - - coefficient: 14.733770977785744
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 45.43548076135091
          powers: {alpha: 3, beta: 1, rudder: 1}
        - coefficient: -0.15325292103617022
          powers: {beta: 1, rudder: 1}
      - - coefficient: 2.2258113967006667
          powers: {beta: 1, rudder: 1}
        - coefficient: 13.778161606951036
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 15.070775408633507
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1.1621735167089375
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
      - - coefficient: 0.03922170738972069
          powers: {rudder: 1}
      - - coefficient: 0.04398204077194971
          powers: {rudder: 1}
      - - coefficient: 0.05379471579507101
          powers: {rudder: 1}
      - - coefficient: 0.0419318066741122
          powers: {rudder: 1}
      - - coefficient: 0.030897474448707475
          powers: {rudder: 1}
      - - coefficient: 0.021513330099787172
          powers: {rudder: 1}
      - - coefficient: 0.017501641611449584
          powers: {rudder: 1}
      - - coefficient: -75.52545822803826
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: 121.30167913851733
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 670.9999161470733
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 0.6526373331829525
          powers: {beta: 4, rudder: 1}
        - coefficient: -0.03752711188636773
          powers: {alpha: 1, rudder: 1}
        - coefficient: -133.7226168038698
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: -0.7503000610139126
          powers: {beta: 2, rudder: 1}
        - coefficient: -911.9604341461903
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: 17.8207693263874
          powers: {beta: 2, rudder: 1}
        - coefficient: 119.47573926343449
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 37.23727839892615
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -25.910479719935225
          powers: {beta: 4, rudder: 1}
        - coefficient: -180.39744663823453
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: -156.09863432609964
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
      - - coefficient: -0.03922170738972069
          powers: {rudder: 1}
      - - coefficient: -0.04398204077194971
          powers: {rudder: 1}
      - - coefficient: -0.05379471579507101
          powers: {rudder: 1}
      - - coefficient: -0.0419318066741122
          powers: {rudder: 1}
      - - coefficient: -0.030897474448707475
          powers: {rudder: 1}
      - - coefficient: -0.021513330099787172
          powers: {rudder: 1}
      - - coefficient: -0.017501641611449584
          powers: {rudder: 1}
      - - coefficient: 75.52545822803826
          powers: {alpha: 3, beta: 2, rudder: 1}
      - - coefficient: -121.30167913851733
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: -670.9999161470733
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.6526373331829525
          powers: {beta: 4, rudder: 1}
        - coefficient: 0.03752711188636773
          powers: {alpha: 1, rudder: 1}
        - coefficient: 133.7226168038698
          powers: {alpha: 2, beta: 4, rudder: 1}
        - coefficient: 0.7503000610139126
          powers: {beta: 2, rudder: 1}
        - coefficient: 911.9604341461903
          powers: {alpha: 3, beta: 4, rudder: 1}
      - - coefficient: -17.8207693263874
          powers: {beta: 2, rudder: 1}
        - coefficient: -119.47573926343449
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -37.23727839892615
          powers: {alpha: 2, beta: 2, rudder: 1}
        - coefficient: 25.910479719935225
          powers: {beta: 4, rudder: 1}
        - coefficient: 180.39744663823453
          powers: {alpha: 1, beta: 4, rudder: 1}
        - coefficient: 156.09863432609964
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
      - - coefficient: 1.5552927355951929
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 3.6723890811450555
          powers: {alpha: 3, beta: 3, rudder: 1}
      - - coefficient: 0.42016166853883347
          powers: {beta: 5, rudder: 1}
        - coefficient: 3.43157701833275
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 11.246197592905038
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
      - - coefficient: -0.047343309943748295
          powers: {rudder: 1}
      - - coefficient: -0.047513567760890885
          powers: {rudder: 1}
      - - coefficient: -0.05448078540365387
          powers: {rudder: 1}
      - - coefficient: -0.04144142712403694
          powers: {rudder: 1}
      - - coefficient: -0.028509025604843707
          powers: {rudder: 1}
      - - coefficient: -0.02471262125153974
          powers: {rudder: 1}
      - - coefficient: -0.02543123775399144
          powers: {rudder: 1}
      - - coefficient: 0.013041989178742847
          powers: {alpha: 1, rudder: 1}
        - coefficient: -0.008141749298916357
          powers: {rudder: 1}
      - - coefficient: 123.65306172624975
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: 7.854999101384815
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -0.6545404953750356
          powers: {beta: 6, rudder: 1}
        - coefficient: -50.036167163983144
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: 0.15345108173072683
          powers: {beta: 2, rudder: 1}
        - coefficient: -4.176776074998108
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 0.010052740996793047
          powers: {rudder: 1}
        - coefficient: 101.85096995309775
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 33.44317106102841
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: 2.7266855185438903
          powers: {beta: 6, rudder: 1}
        - coefficient: -4.634991727412602
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: 51.08280811792386
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -0.482378247973183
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
      - - coefficient: 0.047343309943748295
          powers: {rudder: 1}
      - - coefficient: 0.047513567760890885
          powers: {rudder: 1}
      - - coefficient: 0.05448078540365387
          powers: {rudder: 1}
      - - coefficient: 0.04144142712403694
          powers: {rudder: 1}
      - - coefficient: 0.028509025604843707
          powers: {rudder: 1}
      - - coefficient: 0.02471262125153974
          powers: {rudder: 1}
      - - coefficient: 0.02543123775399144
          powers: {rudder: 1}
      - - coefficient: -0.013041989178742847
          powers: {alpha: 1, rudder: 1}
        - coefficient: 0.008141749298916357
          powers: {rudder: 1}
      - - coefficient: -123.65306172624975
          powers: {alpha: 3, beta: 6, rudder: 1}
        - coefficient: -7.854999101384815
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: 0.6545404953750356
          powers: {beta: 6, rudder: 1}
        - coefficient: 50.036167163983144
          powers: {alpha: 3, beta: 4, rudder: 1}
        - coefficient: -0.15345108173072683
          powers: {beta: 2, rudder: 1}
        - coefficient: 4.176776074998108
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: -0.010052740996793047
          powers: {rudder: 1}
        - coefficient: -101.85096995309775
          powers: {alpha: 2, beta: 6, rudder: 1}
        - coefficient: -33.44317106102841
          powers: {alpha: 1, beta: 6, rudder: 1}
        - coefficient: -2.7266855185438903
          powers: {beta: 6, rudder: 1}
        - coefficient: 4.634991727412602
          powers: {alpha: 1, beta: 2, rudder: 1}
        - coefficient: -51.08280811792386
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: 0.482378247973183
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
      - - coefficient: 106.27268275230675
          powers: {q_hat: 2}
        - coefficient: -8191.619752898604
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -1.2903001683439124
          powers: {q_hat: 1}
        - coefficient: 9.843914806419992
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 1885.9730648865961
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 88295.23231311403
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 19.650540525648797
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 1241.7357511597331
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -2031.1571232378128
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 221.3242246286031
          powers: {q_hat: 2}
        - coefficient: -38366.09666239405
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 8223.242683665323
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: 3.9508581603475363
          powers: {q_hat: 1}
        - coefficient: 88.20410135929093
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -8675.480650328192
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -3347158.8209640426
          powers: {q_hat: 4}
        - coefficient: 13163.475251465057
          powers: {alpha: 3, q_hat: 1}
        - coefficient: -946422.3209870877
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: 8.062460535306851
          powers: {q_hat: 1}
        - coefficient: 64.32522646404945
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -9406975.94478943
          powers: {q_hat: 4}
        - coefficient: 13640984230.914621
          powers: {alpha: 2, q_hat: 4}
        - coefficient: -49702.5939472782
          powers: {q_hat: 3}
        - coefficient: 93415653.77383658
          powers: {alpha: 1, q_hat: 4}
      - - coefficient: 8.471251245768807
          powers: {q_hat: 1}
        - coefficient: 16675.134267380978
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 349.83925146706747
          powers: {q_hat: 2}
        - coefficient: -39594.70757003027
          powers: {q_hat: 3}
        - coefficient: -4857903.560419092
          powers: {q_hat: 4}
        - coefficient: 2408229813.028035
          powers: {alpha: 3, q_hat: 3}
      - - coefficient: 7.196050160436852
          powers: {q_hat: 1}
        - coefficient: 699.5013330546813
          powers: {q_hat: 2}
        - coefficient: 11074.22014072826
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -59.96730511213457
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -229780.54398025217
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 1494363.1934642394
          powers: {alpha: 1, q_hat: 3}
      - - coefficient: 6.078474704106244
          powers: {q_hat: 1}
        - coefficient: 851.9108558963492
          powers: {q_hat: 2}
        - coefficient: -71.58295922072045
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 1148143.992822837
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -150259.08900114006
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -4658327059.344233
          powers: {alpha: 2, q_hat: 4}
      - - coefficient: 2.740848567082203
          powers: {q_hat: 1}
        - coefficient: 446.626793520827
          powers: {q_hat: 2}
        - coefficient: -37.95250724968418
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -6555.186442004503
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 45172.58434472405
          powers: {q_hat: 3}
        - coefficient: 6122730.750604069
          powers: {q_hat: 4}
      - - coefficient: 0.7683574684625691
          powers: {q_hat: 1}
        - coefficient: 318.8657626389318
          powers: {q_hat: 2}
        - coefficient: -18.161326002860214
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -6676.696680830998
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 42599.35773849245
          powers: {q_hat: 3}
        - coefficient: -22697.301855589147
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: 101.31091650885524
          powers: {q_hat: 2}
        - coefficient: 12500.31979446506
          powers: {q_hat: 3}
        - coefficient: -130255.3442705518
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -724103.4616958431
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -337714.0259844297
          powers: {alpha: 2, q_hat: 3}
        - coefficient: 46663.4582677687
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: -21.954087015931268
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 33.442052412677405
          powers: {q_hat: 2}
        - coefficient: -1226.7210305892138
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -1067.8472855306745
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -6283.943812142772
          powers: {alpha: 1, q_hat: 3}
      - - coefficient: 3492.7065326535585
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 0.46204795085082
          powers: {q_hat: 1}
        - coefficient: 618.0193954660624
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -18584.11753335858
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -3.9963673133703597
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 2.273701308422857
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: 122.82921210509639
          powers: {q_hat: 2}
        - coefficient: 0.05177480596357706
          powers: {q_hat: 1}
        - coefficient: 47.16617469689925
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 0.01703088022126759
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2471475.800797031
          powers: {alpha: 3, q_hat: 3}
        - coefficient: -1233.437443722009
          powers: {alpha: 2, q_hat: 2}
      - - coefficient: 212.3560486464711
          powers: {q_hat: 2}
        - coefficient: -2304230.9413636043
          powers: {q_hat: 4}
      - - coefficient: 191.82170062287895
          powers: {q_hat: 2}
        - coefficient: -1853185.5392205252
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
      - - coefficient: -0.9842901043469354
          powers: {beta: 1}
      - - coefficient: -1.0094023722563041
          powers: {beta: 1}
      - - coefficient: -1.0132411455484982
          powers: {beta: 1}
      - - coefficient: -1.0012224232145885
          powers: {beta: 1}
        - coefficient: -0.387618533430402
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.0398448645502136
          powers: {beta: 1}
        - coefficient: -0.30707586825910327
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.1165081115711948
          powers: {beta: 1}
        - coefficient: -0.37141583047243076
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.1412374727727659
          powers: {beta: 1}
        - coefficient: 3.0116536448924536
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.1721548338939064
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.0200941186009322
          powers: {beta: 1}
        - coefficient: -0.15177690526475496
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.004972754653014942
          powers: {beta: 3}
        - coefficient: -61.532226571367836
          powers: {alpha: 3, beta: 1}
        - coefficient: -0.07347571796154162
          powers: {alpha: 1, beta: 5}
        - coefficient: 323.54046234382247
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.8522782986216244
          powers: {alpha: 1, beta: 1}
        - coefficient: -421.3848315035953
          powers: {alpha: 3, beta: 5}
        - coefficient: -43.757715602394896
          powers: {alpha: 2, beta: 5}
        - coefficient: -6.010392749789446
          powers: {alpha: 2, beta: 1}
        - coefficient: 31.824283749029743
          powers: {alpha: 2, beta: 3}
      - - coefficient: -1.2777284426975632
          powers: {beta: 1}
        - coefficient: 1.5570839567257482
          powers: {beta: 3}
        - coefficient: -26.906593213898336
          powers: {alpha: 1, beta: 5}
        - coefficient: -1.329419178807948
          powers: {beta: 5}
        - coefficient: -4.395351395551439
          powers: {alpha: 1, beta: 1}
        - coefficient: 24.40697349123211
          powers: {alpha: 1, beta: 3}
        - coefficient: 31.36541605825457
          powers: {alpha: 2, beta: 3}
        - coefficient: -4.4688023832265875
          powers: {alpha: 2, beta: 1}
        - coefficient: -29.99207924098187
          powers: {alpha: 2, beta: 5}
        - coefficient: 6.501576222000055
          powers: {alpha: 3, beta: 1}
        - coefficient: -3.6737496133675283
          powers: {alpha: 3, beta: 3}
      - - coefficient: -2.605321510210084
          powers: {beta: 1}
        - coefficient: 9.864067014522606
          powers: {beta: 3}
        - coefficient: -32.55193592928471
          powers: {alpha: 1, beta: 5}
        - coefficient: -10.495089018246341
          powers: {beta: 5}
        - coefficient: -0.8937546147276071
          powers: {alpha: 2, beta: 1}
        - coefficient: 29.342056204755963
          powers: {alpha: 1, beta: 3}
        - coefficient: -4.329908999860057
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
      - - coefficient: 0.02859722136905984
          powers: {aileron: 1}
      - - coefficient: 0.032606878363895385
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
      - - coefficient: 3.454774508476755
          powers: {beta: 5, aileron: 1}
        - coefficient: -29.89294259460071
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 282.5174305289606
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -5.080628933775666
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 0.7120677280694164
          powers: {beta: 5, aileron: 1}
        - coefficient: 26.7514317783527
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 334.2099847353756
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 0.5710468834761232
          powers: {beta: 3, aileron: 1}
        - coefficient: 1710.204183790342
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -12.62202372084818
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 2.4030459898772216
          powers: {beta: 3, aileron: 1}
        - coefficient: 4.2594618537892845
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -27.122755362712507
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 12.373976984278881
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -172.8091410494112
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 634.9073005577327
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -3.867103249300749
          powers: {beta: 5, aileron: 1}
      - - coefficient: -79.79103231457803
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.31816629704652394
          powers: {beta: 1, aileron: 1}
        - coefficient: -98.73547011330275
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3346.696400073488
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -5.767508937279632
          powers: {beta: 5, aileron: 1}
        - coefficient: 3.5291335036507605
          powers: {beta: 3, aileron: 1}
      - - coefficient: -15.67099693797295
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1.3496204976376929
          powers: {beta: 1, aileron: 1}
        - coefficient: -560.2930301503783
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 1.7949655684735268
          powers: {beta: 3, aileron: 1}
        - coefficient: -305.48570859782575
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 223.6881155775094
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -7.0614388973933515
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 2488.966831745372
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 429.72982459164854
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4551.937617154572
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -14.847980264429273
          powers: {beta: 3, aileron: 1}
        - coefficient: 691.2305883769897
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 28.858089281639426
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 21.452211693402713
          powers: {beta: 5, aileron: 1}
        - coefficient: -801.2645789160234
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -124.7301817505307
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 163.95857576348072
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 31.233919199439633
          powers: {beta: 1, aileron: 1}
        - coefficient: 268.2632119929589
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -88.5804211794952
          powers: {beta: 3, aileron: 1}
        - coefficient: -600.4074742752427
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -878.1191114128899
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1364.680592520816
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 430.9190271766399
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 90.81952964106863
          powers: {beta: 5, aileron: 1}
        - coefficient: 521.0393378599053
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 3250.0587912819124
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 67.36452145399059
          powers: {beta: 1, aileron: 1}
        - coefficient: 480.19208740806806
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 4697.926898009172
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -6311.391416390844
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -85.69451106990923
          powers: {beta: 3, aileron: 1}
        - coefficient: -1201.9838302008025
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 68.97561686098325
          powers: {beta: 5, aileron: 1}
        - coefficient: -250.93851544443876
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -109.71155770597763
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 16939.450800391285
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
      - - coefficient: -3.454774508476755
          powers: {beta: 5, aileron: 1}
        - coefficient: 29.89294259460071
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -282.5174305289606
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 5.080628933775666
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -0.7120677280694164
          powers: {beta: 5, aileron: 1}
        - coefficient: -26.7514317783527
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -334.2099847353756
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -0.5710468834761232
          powers: {beta: 3, aileron: 1}
        - coefficient: -1710.204183790342
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 12.62202372084818
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -2.4030459898772216
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.2594618537892845
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 27.122755362712507
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -12.373976984278881
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 172.8091410494112
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -634.9073005577327
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 3.867103249300749
          powers: {beta: 5, aileron: 1}
      - - coefficient: 79.79103231457803
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.31816629704652394
          powers: {beta: 1, aileron: 1}
        - coefficient: 98.73547011330275
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3346.696400073488
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 5.767508937279632
          powers: {beta: 5, aileron: 1}
        - coefficient: -3.5291335036507605
          powers: {beta: 3, aileron: 1}
      - - coefficient: 15.67099693797295
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.3496204976376929
          powers: {beta: 1, aileron: 1}
        - coefficient: 560.2930301503783
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -1.7949655684735268
          powers: {beta: 3, aileron: 1}
        - coefficient: 305.48570859782575
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -223.6881155775094
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 7.0614388973933515
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -2488.966831745372
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -429.72982459164854
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4551.937617154572
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 14.847980264429273
          powers: {beta: 3, aileron: 1}
        - coefficient: -691.2305883769897
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -28.858089281639426
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -21.452211693402713
          powers: {beta: 5, aileron: 1}
        - coefficient: 801.2645789160234
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 124.7301817505307
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -163.95857576348072
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -31.233919199439633
          powers: {beta: 1, aileron: 1}
        - coefficient: -268.2632119929589
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 88.5804211794952
          powers: {beta: 3, aileron: 1}
        - coefficient: 600.4074742752427
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 878.1191114128899
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1364.680592520816
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -430.9190271766399
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -90.81952964106863
          powers: {beta: 5, aileron: 1}
        - coefficient: -521.0393378599053
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -3250.0587912819124
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -67.36452145399059
          powers: {beta: 1, aileron: 1}
        - coefficient: -480.19208740806806
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -4697.926898009172
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 6311.391416390844
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 85.69451106990923
          powers: {beta: 3, aileron: 1}
        - coefficient: 1201.9838302008025
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -68.97561686098325
          powers: {beta: 5, aileron: 1}
        - coefficient: 250.93851544443876
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 109.71155770597763
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -16939.450800391285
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
      - - coefficient: -0.10903466763140492
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.02511748063766536
          powers: {aileron: 1}
      - - coefficient: -0.02647309054335723
          powers: {aileron: 1}
      - - coefficient: -0.045600843238470704
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.025042329518409415
          powers: {aileron: 1}
      - - coefficient: -0.039524405771366115
          powers: {aileron: 1}
      - - coefficient: -0.029540458702048373
          powers: {aileron: 1}
        - coefficient: 1.4623900344850773
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.03533789282979461
          powers: {aileron: 1}
      - - coefficient: -0.028381571505948777
          powers: {aileron: 1}
        - coefficient: 0.18906094303330695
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
      - - coefficient: -2503.0155977243853
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -0.5129872394676553
          powers: {beta: 3, aileron: 1}
        - coefficient: 286.41883643999364
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 10.157248529988426
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.8816508596138993
          powers: {beta: 5, aileron: 1}
        - coefficient: 50.51383393995789
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 0.6678991738009431
          powers: {beta: 5, aileron: 1}
        - coefficient: -13.186833252684849
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2034.4270547407118
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -16.185299046761646
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.04467330719803768
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.2950998320779544
          powers: {beta: 3, aileron: 1}
        - coefficient: -236.7604708619978
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 6.4827529548278875
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 1.2025095186319743
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.14360728229139744
          powers: {beta: 1, aileron: 1}
        - coefficient: -9.86862309398894
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 11.851173188087246
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -23.045791525193305
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 674.591865043891
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -78.21348204961133
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.8802786768823654
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 165.92369396711257
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.08865194864725896
          powers: {beta: 1, aileron: 1}
        - coefficient: 2.721048745100128
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.1482730331092816
          powers: {beta: 3, aileron: 1}
      - - coefficient: 4.061961684386324
          powers: {beta: 3, aileron: 1}
        - coefficient: 4.724622635526972
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -11.767609802092052
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -5.106211982233055
          powers: {beta: 5, aileron: 1}
      - - coefficient: -937.1683644933381
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -116.654109463118
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 6.1697397641557625
          powers: {beta: 3, aileron: 1}
        - coefficient: -7.428585249130113
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.0321291161495974
          powers: {beta: 1, aileron: 1}
        - coefficient: 811.9437798857421
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 7.515471085565054
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -16.632659335156568
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -8.334178132896108
          powers: {beta: 1, aileron: 1}
        - coefficient: -79.49011114172512
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1668.9187473016495
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 183.96411287977787
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4106.197376078839
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 130.6770411549908
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -14.18860847063612
          powers: {beta: 5, aileron: 1}
        - coefficient: -1107.4976027478547
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 1438.0483739250071
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 13.32699276018071
          powers: {beta: 3, aileron: 1}
      - - coefficient: -3.1235649366013187
          powers: {beta: 1, aileron: 1}
        - coefficient: 217.51806895391084
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -969.462069046266
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -561.3248433959213
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -90.05250456533197
          powers: {beta: 3, aileron: 1}
        - coefficient: 178.94362655281574
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 97.85813329310655
          powers: {beta: 5, aileron: 1}
        - coefficient: 106.71762967911782
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 921.2288994372042
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2333.382199643915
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
      - - coefficient: 2503.0155977243853
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 0.5129872394676553
          powers: {beta: 3, aileron: 1}
        - coefficient: -286.41883643999364
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -10.157248529988426
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.8816508596138993
          powers: {beta: 5, aileron: 1}
        - coefficient: -50.51383393995789
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -0.6678991738009431
          powers: {beta: 5, aileron: 1}
        - coefficient: 13.186833252684849
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2034.4270547407118
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 16.185299046761646
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.04467330719803768
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.2950998320779544
          powers: {beta: 3, aileron: 1}
        - coefficient: 236.7604708619978
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -6.4827529548278875
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -1.2025095186319743
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.14360728229139744
          powers: {beta: 1, aileron: 1}
        - coefficient: 9.86862309398894
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -11.851173188087246
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 23.045791525193305
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -674.591865043891
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 78.21348204961133
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.8802786768823654
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -165.92369396711257
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.08865194864725896
          powers: {beta: 1, aileron: 1}
        - coefficient: -2.721048745100128
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.1482730331092816
          powers: {beta: 3, aileron: 1}
      - - coefficient: -4.061961684386324
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.724622635526972
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 11.767609802092052
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 5.106211982233055
          powers: {beta: 5, aileron: 1}
      - - coefficient: 937.1683644933381
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 116.654109463118
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -6.1697397641557625
          powers: {beta: 3, aileron: 1}
        - coefficient: 7.428585249130113
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.0321291161495974
          powers: {beta: 1, aileron: 1}
        - coefficient: -811.9437798857421
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -7.515471085565054
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 16.632659335156568
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: 8.334178132896108
          powers: {beta: 1, aileron: 1}
        - coefficient: 79.49011114172512
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1668.9187473016495
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -183.96411287977787
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4106.197376078839
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -130.6770411549908
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 14.18860847063612
          powers: {beta: 5, aileron: 1}
        - coefficient: 1107.4976027478547
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -1438.0483739250071
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -13.32699276018071
          powers: {beta: 3, aileron: 1}
      - - coefficient: 3.1235649366013187
          powers: {beta: 1, aileron: 1}
        - coefficient: -217.51806895391084
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 969.462069046266
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 561.3248433959213
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 90.05250456533197
          powers: {beta: 3, aileron: 1}
        - coefficient: -178.94362655281574
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -97.85813329310655
          powers: {beta: 5, aileron: 1}
        - coefficient: -106.71762967911782
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -921.2288994372042
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2333.382199643915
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
      - - coefficient: 0.09313677372911094
          powers: {rudder: 1}
      - - coefficient: 0.09030628047615391
          powers: {rudder: 1}
      - []
      - []
      - []
      - - coefficient: 323.00128289364505
          powers: {alpha: 3, rudder: 1}
        - coefficient: 45.38787313229858
          powers: {alpha: 2, rudder: 1}
        - coefficient: -0.16494549687877236
          powers: {rudder: 1}
        - coefficient: -384.42360473485655
          powers: {alpha: 3, beta: 2, rudder: 1}
        - coefficient: -30.264105286233207
          powers: {alpha: 2, beta: 2, rudder: 1}
      - - coefficient: 6.247722197018006
          powers: {rudder: 1}
        - coefficient: 40.1600263054477
          powers: {alpha: 1, rudder: 1}
        - coefficient: -25.00175050793525
          powers: {alpha: 2, rudder: 1}
        - coefficient: -6.745764359127254
          powers: {beta: 2, rudder: 1}
        - coefficient: -46.759685060002354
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
      - - coefficient: 0.7786460407637512
          powers: {beta: 3, rudder: 1}
      - - coefficient: 0.7596931603851348
          powers: {beta: 3, rudder: 1}
      - - coefficient: -167.33448555835184
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 1172.1501215902945
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -1330.6791510472603
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -2.551286613365748
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 35.4209806864599
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: -43.6787852948482
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: 13041.408311508947
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: 7.254061617127307
          powers: {beta: 1, rudder: 1}
        - coefficient: -159.23701322365307
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -30.823274888167045
          powers: {beta: 3, rudder: 1}
        - coefficient: 35.1881466630486
          powers: {beta: 5, rudder: 1}
        - coefficient: -16868.01352227139
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: -2449.1120047778095
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: -92.34768546340837
          powers: {beta: 3, rudder: 1}
        - coefficient: -59.088533671668046
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: 104.96272293032882
          powers: {beta: 5, rudder: 1}
        - coefficient: 591.1162693909638
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -3390.4637327904616
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 4670.348338171639
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 6.242411220918457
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
      - - coefficient: -0.7786460407637512
          powers: {beta: 3, rudder: 1}
      - - coefficient: -0.7596931603851348
          powers: {beta: 3, rudder: 1}
      - - coefficient: 167.33448555835184
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -1172.1501215902945
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 1330.6791510472603
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 2.551286613365748
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -35.4209806864599
          powers: {alpha: 1, beta: 3, rudder: 1}
        - coefficient: 43.6787852948482
          powers: {alpha: 1, beta: 5, rudder: 1}
      - - coefficient: -13041.408311508947
          powers: {alpha: 3, beta: 3, rudder: 1}
        - coefficient: -7.254061617127307
          powers: {beta: 1, rudder: 1}
        - coefficient: 159.23701322365307
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 30.823274888167045
          powers: {beta: 3, rudder: 1}
        - coefficient: -35.1881466630486
          powers: {beta: 5, rudder: 1}
        - coefficient: 16868.01352227139
          powers: {alpha: 3, beta: 5, rudder: 1}
        - coefficient: 2449.1120047778095
          powers: {alpha: 3, beta: 1, rudder: 1}
      - - coefficient: 92.34768546340837
          powers: {beta: 3, rudder: 1}
        - coefficient: 59.088533671668046
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -104.96272293032882
          powers: {beta: 5, rudder: 1}
        - coefficient: -591.1162693909638
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: 3390.4637327904616
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: -4670.348338171639
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: -6.242411220918457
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
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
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
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      hold: rational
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
      - - coefficient: 23.238120826864474
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: 105.66723328926726
          powers: {alpha: 1, p_hat: 3}
      - - coefficient: -0.7848903880408739
          powers: {alpha: 1, p_hat: 1}
      - - coefficient: 6.642650807370859
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: -0.27705553327943827
          powers: {p_hat: 1}
        - coefficient: -1.0633038823336856
          powers: {alpha: 2, p_hat: 1}
      - - coefficient: 3.002505740500239
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -4915.215835480885
          powers: {alpha: 1, p_hat: 5}
        - coefficient: -48726.80453857937
          powers: {p_hat: 7}
      - - coefficient: 0.6261082465277714
          powers: {p_hat: 1}
        - coefficient: -56.80762361795185
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -4330.731816971246
          powers: {p_hat: 5}
        - coefficient: 5810.637634984252
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 191.97603001100512
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -0.9586806957368255
          powers: {p_hat: 2}
      - - coefficient: -11.257957277120195
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 5479263.001396682
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 937.3361113269251
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -300.765840575294
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -0.31271417157028397
          powers: {p_hat: 1}
        - coefficient: 35.62313135348098
          powers: {p_hat: 3}
      - - coefficient: 158.77878441637108
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 19364.375705546572
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -1.1139318063904553
          powers: {p_hat: 1}
        - coefficient: 91.03518396233844
          powers: {p_hat: 3}
        - coefficient: -2004168.6101257927
          powers: {alpha: 2, p_hat: 5}
        - coefficient: 61927919.78330324
          powers: {alpha: 3, p_hat: 7}
      - - coefficient: -46239.460707062135
          powers: {p_hat: 5}
        - coefficient: -11619454.978740431
          powers: {alpha: 1, p_hat: 7}
        - coefficient: -11953.235696859
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -42382.3980610785
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 741.6072430153622
          powers: {p_hat: 3}
        - coefficient: -1.7034559635009354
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
      - - coefficient: 0.7263940078890097
          powers: {r_hat: 1}
        - coefficient: 132.5960532027422
          powers: {r_hat: 4}
      - - coefficient: 0.796964270103473
          powers: {r_hat: 1}
        - coefficient: 141.28356194056153
          powers: {r_hat: 4}
      - - coefficient: 0.8980486205466259
          powers: {r_hat: 1}
      - - coefficient: 0.9584180603286124
          powers: {r_hat: 1}
        - coefficient: -216.18025239772177
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -15.504841379090276
          powers: {r_hat: 3}
      - - coefficient: -2.626283143063482
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 0.9305790975241689
          powers: {r_hat: 1}
        - coefficient: -25.09561685761735
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 34.94152152214308
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -48.29436929838956
          powers: {r_hat: 3}
        - coefficient: 1341.8018133643388
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: -9.335917355239168
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -0.7147339075252552
          powers: {r_hat: 1}
        - coefficient: 372.2978136670592
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 1179.6033272892032
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 34.68170014112613
          powers: {r_hat: 3}
        - coefficient: 55.869942629220176
          powers: {alpha: 3, r_hat: 1}
      - - coefficient: -2.3772994518747432
          powers: {r_hat: 1}
        - coefficient: 152.4424298308182
          powers: {r_hat: 3}
        - coefficient: 24.342418125705372
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -6.81969105981962
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -2536.5331275751228
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 526.3256574703211
          powers: {alpha: 1, r_hat: 3}
      - - coefficient: -0.8031254018005687
          powers: {r_hat: 1}
        - coefficient: 17.49931963317251
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -1446.5535887196954
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -190.12983868017082
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 613.8553933183324
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 13.337700063455312
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: -8814.417952980479
          powers: {r_hat: 5}
        - coefficient: 101.16365807138713
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -15067.202160387544
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -7.578108048410297
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 0.527518985089052
          powers: {r_hat: 1}
        - coefficient: 13231931.588512272
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: 817146.9103632624
          powers: {r_hat: 7}
        - coefficient: 0.6517600052101703
          powers: {r_hat: 1}
        - coefficient: -18918.327655006407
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
      - - coefficient: -175.4354667481624
          powers: {alpha: 3}
        - coefficient: 0.41082943498394725
          powers: {}
        - coefficient: -5.590266939970615
          powers: {alpha: 1}
        - coefficient: -1043.2835155929977
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.8423484599215729
          powers: {beta: 2}
        - coefficient: -8.409155079146318
          powers: {alpha: 1, beta: 4}
        - coefficient: 951.2263914254739
          powers: {alpha: 3, beta: 2}
        - coefficient: 1.1606311136322571
          powers: {beta: 4}
        - coefficient: 8.532999203456418
          powers: {alpha: 1, beta: 2}
        - coefficient: 30.547517568486562
          powers: {alpha: 2}
        - coefficient: -233.28590693881839
          powers: {alpha: 2, beta: 2}
        - coefficient: 338.4705485966584
          powers: {alpha: 2, beta: 4}
      - - coefficient: -4.9701183919235685
          powers: {alpha: 1}
        - coefficient: -0.37668551242774384
          powers: {}
        - coefficient: 3.999862520988012
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.03409906500502438
          powers: {beta: 6}
        - coefficient: 1.3783375651069558
          powers: {alpha: 2}
        - coefficient: 113.34513055466677
          powers: {alpha: 3}
        - coefficient: -0.7677753281548458
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.6646947005793041
          powers: {beta: 4}
        - coefficient: -773.4736354321785
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.842866695804931
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.07554128055167256
          powers: {beta: 2}
        - coefficient: -2.389084609718975
          powers: {alpha: 2, beta: 2}
        - coefficient: 4.714144864340403
          powers: {alpha: 2, beta: 4}
        - coefficient: 1063.1450251438418
          powers: {alpha: 3, beta: 4}
      - - coefficient: -0.8974861071333197
          powers: {}
        - coefficient: -2.4320140503311976
          powers: {alpha: 1}
        - coefficient: 0.6160542077320783
          powers: {beta: 2}
        - coefficient: 21.389129954077074
          powers: {alpha: 2}
        - coefficient: 2.051956133041485
          powers: {alpha: 1, beta: 2}
        - coefficient: -47.69736431479836
          powers: {alpha: 2, beta: 2}
        - coefficient: -3.261300716286931
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.029868368972312022
          powers: {beta: 4}
        - coefficient: 63.06578980915907
          powers: {alpha: 2, beta: 4}
        - coefficient: 14.712401198107699
          powers: {alpha: 3}
        - coefficient: -50.764032477410176
          powers: {alpha: 3, beta: 2}
        - coefficient: 210.7513523454205
          powers: {alpha: 3, beta: 4}
        - coefficient: 0.08394880908588619
          powers: {alpha: 1, beta: 6}
        - coefficient: -17.97503418202751
          powers: {alpha: 2, beta: 6}
      - - coefficient: -1.0511219554748685
          powers: {}
        - coefficient: -1.134675856526803
          powers: {alpha: 1}
        - coefficient: 0.610727508339201
          powers: {beta: 2}
        - coefficient: 19.322084218053167
          powers: {alpha: 2, beta: 2}
        - coefficient: -29.913338518210626
          powers: {alpha: 3}
        - coefficient: 11.71157700109046
          powers: {alpha: 2, beta: 6}
        - coefficient: -5.480939466160287
          powers: {alpha: 2}
        - coefficient: 13.734967569590737
          powers: {alpha: 3, beta: 2}
        - coefficient: 57.599781899010885
          powers: {alpha: 3, beta: 4}
        - coefficient: -18.503691707786814
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.013795188524766208
          powers: {beta: 4}
        - coefficient: 0.256583361370104
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.006749889190592414
          powers: {beta: 6}
        - coefficient: -196.11080907176526
          powers: {alpha: 3, beta: 6}
      - - coefficient: -1.2306506183558064
          powers: {}
        - coefficient: 0.7340078390994009
          powers: {beta: 2}
        - coefficient: -1.5737993785904925
          powers: {alpha: 1}
        - coefficient: 1.6361209781766988
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.5338308073918339
          powers: {alpha: 2, beta: 2}
        - coefficient: -39.47420096498158
          powers: {alpha: 3}
        - coefficient: 72.89110551148482
          powers: {alpha: 3, beta: 2}
        - coefficient: 3.2506062995300775
          powers: {alpha: 2}
        - coefficient: -0.01859276772859886
          powers: {beta: 4}
        - coefficient: 0.012736453600983967
          powers: {beta: 6}
        - coefficient: -0.13293274517859804
          powers: {alpha: 1, beta: 4}
        - coefficient: -0.02849564237848535
          powers: {alpha: 1, beta: 6}
        - coefficient: 5.9641386396640375
          powers: {alpha: 2, beta: 4}
        - coefficient: -43.391886951720984
          powers: {alpha: 3, beta: 4}
      - - coefficient: -1.4285806341618257
          powers: {}
        - coefficient: 1.0212982872103307
          powers: {beta: 2}
        - coefficient: -1.2224197350312604
          powers: {alpha: 1}
        - coefficient: 1.1682531907630347
          powers: {alpha: 1, beta: 2}
        - coefficient: 4.858295165520142
          powers: {alpha: 2}
        - coefficient: -15.497329032997719
          powers: {alpha: 2, beta: 2}
        - coefficient: -49.23466827505869
          powers: {alpha: 3, beta: 2}
        - coefficient: 18.685163836251437
          powers: {alpha: 3}
        - coefficient: -0.023561395512818332
          powers: {beta: 4}
        - coefficient: 0.016026919371514365
          powers: {beta: 6}
        - coefficient: -0.010513237532517629
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.08334933651625873
          powers: {alpha: 2, beta: 6}
        - coefficient: 0.003637760186788816
          powers: {alpha: 1, beta: 6}
        - coefficient: -0.5806233310461226
          powers: {alpha: 2, beta: 4}
      - - coefficient: -1.6199525384322933
          powers: {}
        - coefficient: 1.1445755681890086
          powers: {beta: 2}
        - coefficient: -0.9234922491828246
          powers: {alpha: 1}
        - coefficient: -3.719323607986572
          powers: {alpha: 2}
        - coefficient: 10.825678006812087
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.18383442889783716
          powers: {alpha: 1, beta: 2}
        - coefficient: 14.673643289803328
          powers: {alpha: 3}
        - coefficient: -50.17879239993385
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.027023801753125923
          powers: {beta: 4}
        - coefficient: 0.01816982432269367
          powers: {beta: 6}
        - coefficient: 0.3509900333006134
          powers: {alpha: 2, beta: 4}
        - coefficient: -1.62713747565884
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.09146249434271254
          powers: {alpha: 2, beta: 6}
        - coefficient: -1.122711597552151
          powers: {alpha: 3, beta: 6}
      - - coefficient: -1.783501860680146
          powers: {}
        - coefficient: 1.0998721302024608
          powers: {beta: 2}
        - coefficient: -0.6593535653471649
          powers: {alpha: 1}
        - coefficient: -0.4359102444839875
          powers: {alpha: 1, beta: 2}
        - coefficient: 3.0566396817136217
          powers: {alpha: 2}
        - coefficient: -8.784934675739866
          powers: {alpha: 2, beta: 2}
        - coefficient: -15.636737696669513
          powers: {alpha: 3}
        - coefficient: 4.970223388276832
          powers: {alpha: 3, beta: 1}
        - coefficient: 39.294307762255805
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.7166628394208251
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.012215113875980123
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.026676053851571103
          powers: {beta: 4}
        - coefficient: -0.0005551690889843404
          powers: {beta: 1}
        - coefficient: 0.018757451859473803
          powers: {beta: 6}
      - - coefficient: -1.8644761350375199
          powers: {}
        - coefficient: 0.6695854204924735
          powers: {beta: 2}
        - coefficient: -0.5275668826529498
          powers: {alpha: 1}
        - coefficient: -1.3568781060504782
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.832205014539423
          powers: {alpha: 2, beta: 2}
        - coefficient: 0.009650453097374317
          powers: {beta: 1}
        - coefficient: 0.1781440359921688
          powers: {alpha: 1, beta: 1}
        - coefficient: -1.8000583631766118
          powers: {alpha: 3}
        - coefficient: 1.1641563090647256
          powers: {alpha: 3, beta: 1}
        - coefficient: -0.48792948280206316
          powers: {alpha: 2, beta: 1}
        - coefficient: 3.013816270519821
          powers: {alpha: 3, beta: 2}
        - coefficient: 0.3984221715388064
          powers: {alpha: 2}
        - coefficient: -0.007116221059470944
          powers: {beta: 4}
        - coefficient: 0.0014064170272260782
          powers: {alpha: 1, beta: 4}
      - - coefficient: -1.9703897145335914
          powers: {}
        - coefficient: -2.3170347661032964
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.18004670471097003
          powers: {alpha: 1}
        - coefficient: 0.036467020932357506
          powers: {beta: 1}
        - coefficient: 0.04812144527581704
          powers: {beta: 2}
        - coefficient: 0.945109351736073
          powers: {alpha: 2}
        - coefficient: -0.27463322173776167
          powers: {alpha: 2, beta: 1}
        - coefficient: 15.590642165627887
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
      - - coefficient: -0.16859887147653516
          powers: {elevator: 1}
        - coefficient: -1.1454446542325907
          powers: {beta: 6, elevator: 1}
        - coefficient: 5.705385070972383
          powers: {alpha: 3, elevator: 1}
        - coefficient: -71.659786464695
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 48.03034121537637
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -5.353590618118761
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 1.7535435538903514
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -13.37148176658759
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 48.985899555651535
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -94.93486683328335
          powers: {alpha: 2, beta: 3, elevator: 1}
      - - coefficient: -0.09867453517421369
          powers: {elevator: 1}
        - coefficient: 1.1808306197267815
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.798307904989208
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.6083770297375548
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.909780284602904
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -33.22408736603751
          powers: {alpha: 3, elevator: 1}
        - coefficient: 73.38294751414129
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 0.5415349838333087
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.308297727674635
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -196.95063387746578
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -0.010905687114120358
          powers: {elevator: 1}
        - coefficient: -0.21015986829072
          powers: {beta: 3, elevator: 1}
        - coefficient: -4.980969441787933
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -19.89768069371491
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.1808179789401715
          powers: {alpha: 1, elevator: 1}
        - coefficient: 12.719178186362232
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -575.9235234617923
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 4.7915977865277535
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.20589694541535394
          powers: {beta: 2, elevator: 1}
        - coefficient: 18.064212945962492
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.05132542625505296
          powers: {elevator: 1}
        - coefficient: -0.052234688677100585
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.0889208822340124
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.4216872162589225
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.03052642865149055
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.7368905678741151
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 10.997280981738129
          powers: {alpha: 2, elevator: 1}
        - coefficient: -899.7195200489716
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -0.03941922450379683
          powers: {elevator: 1}
        - coefficient: -9.271003486369295
          powers: {alpha: 2, elevator: 1}
        - coefficient: 33.445883975438946
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 65.16766778722655
          powers: {alpha: 3, elevator: 1}
        - coefficient: -31.88361444322061
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.11961399231714892
          powers: {elevator: 1}
        - coefficient: -1.318264136507138
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.504107623954875
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.7063038584154885
          powers: {beta: 4, elevator: 1}
        - coefficient: 5.734463719817853
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -7.844494342564776
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -7.180642545019135
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.26926516335484124
          powers: {elevator: 1}
        - coefficient: -1.0048347895651486
          powers: {alpha: 1, elevator: 1}
        - coefficient: -10.263584790497942
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.8463412179641435
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.231581998907354
          powers: {beta: 4, elevator: 1}
        - coefficient: -14.573411962045473
          powers: {alpha: 3, elevator: 1}
        - coefficient: 6.999586608739524
          powers: {alpha: 2, elevator: 1}
        - coefficient: 4.771795729014403
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -29.11495235132285
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -0.35700723968576875
          powers: {elevator: 1}
        - coefficient: -3.378682535102968
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.1749485399995496
          powers: {alpha: 2, elevator: 1}
        - coefficient: -247.62012976701504
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 38.58408970001964
          powers: {alpha: 3, elevator: 1}
        - coefficient: 9.974676170064779
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: 0.10624121280113659
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.4081280889822536
          powers: {beta: 2, elevator: 1}
        - coefficient: -8.167836075364132
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -7.40145683083453
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 5.204571990317306
          powers: {alpha: 1, elevator: 1}
        - coefficient: -17.610398760969
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 0.5282776880557912
          powers: {beta: 2, elevator: 1}
        - coefficient: 10.746564858362344
          powers: {alpha: 2, elevator: 1}
        - coefficient: -17.695183905658595
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.17528661531879344
          powers: {elevator: 1}
        - coefficient: -8.306578014687997
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -6.111365484667595
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.0787355222159867
          powers: {beta: 1, elevator: 1}
        - coefficient: 0.4637297923740125
          powers: {alpha: 1, beta: 1, elevator: 1}
      - - coefficient: 2.725594251683455
          powers: {elevator: 1}
        - coefficient: -12.506738848600149
          powers: {beta: 4, elevator: 1}
        - coefficient: 10.467083381390864
          powers: {alpha: 1, elevator: 1}
        - coefficient: -27.26299966763719
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -52.71663424387681
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.17071528031870292
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.816469970429444
          powers: {beta: 2, elevator: 1}
        - coefficient: -9.153606831981648
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 163.731577749569
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.6859362040930058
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
      - - coefficient: -0.2268586154464138
          powers: {elevator: 1}
        - coefficient: 1.1483833477709435
          powers: {beta: 4, elevator: 1}
        - coefficient: -2.182811000882615
          powers: {beta: 3, elevator: 1}
        - coefficient: -187.76320241407782
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -2.1896780226076014
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.5892972874248018
          powers: {alpha: 1, elevator: 1}
        - coefficient: 3.2892924705369193
          powers: {beta: 5, elevator: 1}
        - coefficient: 540.5467007387329
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -2.034343856713511
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.26015766756701175
          powers: {beta: 1, elevator: 1}
      - - coefficient: -0.2769133918804515
          powers: {elevator: 1}
        - coefficient: -1.779369152427137
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.7467586796509946
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.4685707452398455
          powers: {beta: 5, elevator: 1}
        - coefficient: 69.5755795721318
          powers: {alpha: 3, elevator: 1}
        - coefficient: 321.51254419830633
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -0.5005691743700106
          powers: {beta: 3, elevator: 1}
        - coefficient: 4.693776297426404
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 57.19085946477997
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -2384.919701256211
          powers: {alpha: 3, beta: 5, elevator: 1}
      - - coefficient: -0.3636747849765286
          powers: {elevator: 1}
        - coefficient: 0.5386147622758586
          powers: {beta: 4, elevator: 1}
        - coefficient: 20.674591069292212
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.4128721768077597
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.10044210122080957
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -3.426190535740496
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 4.860832839049961
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -14.20023486247765
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -0.16857086852183698
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.30670667032047294
          powers: {elevator: 1}
        - coefficient: 1.2556044593164601
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.388298154645663
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 0.1506704980703012
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.15170624728283547
          powers: {beta: 5, elevator: 1}
        - coefficient: -3.8712042353735328
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 140.73508528979343
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.2311591734434025
          powers: {elevator: 1}
        - coefficient: 0.7137899647700299
          powers: {alpha: 1, elevator: 1}
      - - coefficient: -0.15497772267151524
          powers: {elevator: 1}
        - coefficient: 1.0217513921321562
          powers: {alpha: 1, elevator: 1}
        - coefficient: 270.87031190552955
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 7.995461509144971
          powers: {alpha: 2, elevator: 1}
        - coefficient: -130.74243690141097
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.2379368544200258
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: 1.9827510616888824
          powers: {alpha: 1, elevator: 1}
        - coefficient: 215.92004878083156
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 25.523100033098068
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -20.348987280944844
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1.5418299791279855
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.027728685773847263
          powers: {elevator: 1}
        - coefficient: -11.891058955795955
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.597297911834253
          powers: {beta: 2, elevator: 1}
        - coefficient: -12.432278153430302
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 57.87499263408938
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: 6.613897062906899
          powers: {beta: 4, elevator: 1}
        - coefficient: 25.195806998013715
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -55.72735084498894
          powers: {alpha: 3, elevator: 1}
        - coefficient: -6.202696942132735
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.2501022287336208
          powers: {elevator: 1}
        - coefficient: 0.12013733899195539
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.303571713956979
          powers: {beta: 2, elevator: 1}
        - coefficient: -18.056860524285014
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 144.71088425861376
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -7.368611776875498
          powers: {alpha: 2, beta: 1, elevator: 1}
      - - coefficient: -9.0296425654391
          powers: {alpha: 1, elevator: 1}
        - coefficient: -20.8489994699159
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.9430865370287205
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: 37.91203796483861
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.5231972598103308
          powers: {elevator: 1}
        - coefficient: 80.71556089421345
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 10.526385192419133
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 13.343679757691282
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.16378813409220408
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.0136274692936325
          powers: {beta: 2, elevator: 1}
      - - coefficient: -5.092012973040925
          powers: {elevator: 1}
        - coefficient: 43.73404501047388
          powers: {beta: 4, elevator: 1}
        - coefficient: -21.590838788573002
          powers: {alpha: 1, elevator: 1}
        - coefficient: 141.54053487494437
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -27.53065711444227
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.330174484473456
          powers: {beta: 1, elevator: 1}
        - coefficient: 124.2372620449067
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -21.095066255290554
          powers: {beta: 6, elevator: 1}
        - coefficient: -99.88400283750673
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.7094840015629515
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
      hold: rational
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
      hold: rational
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
      - - coefficient: 0.1622412586817562
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.07305716493982978
          powers: {beta: 1, aileron: 1}
      - - coefficient: 0.013799372813698956
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.08703228980533823
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 2.5689365902119006
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 0.030293496422739236
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.321355925424432
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 79.8198838591116
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -46.63267155124453
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -0.7073507043201464
          powers: {beta: 1, aileron: 1}
        - coefficient: -6.992832749515424
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1.0862957610560322
          powers: {beta: 3, aileron: 1}
        - coefficient: 11.523411729718594
          powers: {alpha: 1, beta: 3, aileron: 1}
      - - coefficient: -10.67117772082018
          powers: {beta: 5, aileron: 1}
        - coefficient: -2.979915164002791
          powers: {beta: 1, aileron: 1}
        - coefficient: 10.681674416073784
          powers: {beta: 3, aileron: 1}
        - coefficient: 58.43960880959993
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -141.1460175728688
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
      - - coefficient: -0.2377824903751847
          powers: {aileron: 1}
        - coefficient: 1.554644973023707
          powers: {beta: 2, aileron: 1}
        - coefficient: -7.5665247811618075
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.62970589243243
          powers: {beta: 4, aileron: 1}
        - coefficient: -98.77528379232406
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.6551109439237469
          powers: {alpha: 1, aileron: 1}
        - coefficient: 102.56266056176932
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.17322039615782
          powers: {aileron: 1}
        - coefficient: -10.740203867505972
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.2662226313625663
          powers: {beta: 2, aileron: 1}
        - coefficient: 14.843673906883863
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1238.7464077059772
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -2.8735251015810115
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.17994789705935088
          powers: {aileron: 1}
        - coefficient: -9.66764446241285
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1.1293812384794966
          powers: {beta: 2, aileron: 1}
        - coefficient: 270.0706149585998
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 814.7842030595522
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.7261595600922213
          powers: {alpha: 1, aileron: 1}
        - coefficient: 97.53217985612747
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.3044594065545043
          powers: {beta: 4, aileron: 1}
        - coefficient: -370.6059234475329
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.14554925024490478
          powers: {aileron: 1}
        - coefficient: 23.47668579700584
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -1946.7688218985927
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.21434657322319234
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.3324981865954751
          powers: {beta: 2, aileron: 1}
        - coefficient: 56.25155410216618
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 409.87706067380753
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -24.39437208439524
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.08902035942696396
          powers: {aileron: 1}
        - coefficient: -45.68261137738444
          powers: {alpha: 3, aileron: 1}
        - coefficient: -66.59415651476444
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.7845194610128661
          powers: {beta: 2, aileron: 1}
        - coefficient: -17.919626753999466
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.9936597148099314
          powers: {beta: 4, aileron: 1}
      - - coefficient: 193.72039725689268
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.027676468079899666
          powers: {aileron: 1}
        - coefficient: -3.3218773223696085
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 85.94629866769968
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.3402493662839054
          powers: {beta: 4, aileron: 1}
        - coefficient: 2.784531578030587
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 37.123417590911906
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 4.385833684843703
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.058930960637848896
          powers: {aileron: 1}
        - coefficient: -4.191600478841099
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2.478801509647308
          powers: {alpha: 2, aileron: 1}
        - coefficient: -240.39679953872303
          powers: {alpha: 3, aileron: 1}
        - coefficient: 709.9297930408434
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -93.35730419143464
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.22775453451624353
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.3123005565784844
          powers: {aileron: 1}
        - coefficient: -108.06058020371258
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -3.8431599660079785
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1650.0498752929363
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 2081.119059603206
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.2247857003482239
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.5012537368410876
          powers: {alpha: 1, aileron: 1}
        - coefficient: -18.722111473569278
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: -14.520726794301442
          powers: {beta: 4, aileron: 1}
        - coefficient: -51.56060983132306
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.7129477275324498
          powers: {alpha: 1, aileron: 1}
        - coefficient: -261.12015407850896
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.08712058034228488
          powers: {aileron: 1}
        - coefficient: 4.421129790011236
          powers: {beta: 2, aileron: 1}
      - - coefficient: -843.1049566139995
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -19.941906147431133
          powers: {beta: 4, aileron: 1}
        - coefficient: 4.886638404441931
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.2859203342004778
          powers: {aileron: 1}
        - coefficient: -0.5884173201967192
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
      - - coefficient: 0.2377824903751847
          powers: {aileron: 1}
        - coefficient: -1.554644973023707
          powers: {beta: 2, aileron: 1}
        - coefficient: 7.5665247811618075
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.62970589243243
          powers: {beta: 4, aileron: 1}
        - coefficient: 98.77528379232406
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.6551109439237469
          powers: {alpha: 1, aileron: 1}
        - coefficient: -102.56266056176932
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.17322039615782
          powers: {aileron: 1}
        - coefficient: 10.740203867505972
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.2662226313625663
          powers: {beta: 2, aileron: 1}
        - coefficient: -14.843673906883863
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1238.7464077059772
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 2.8735251015810115
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.17994789705935088
          powers: {aileron: 1}
        - coefficient: 9.66764446241285
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1.1293812384794966
          powers: {beta: 2, aileron: 1}
        - coefficient: -270.0706149585998
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -814.7842030595522
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.7261595600922213
          powers: {alpha: 1, aileron: 1}
        - coefficient: -97.53217985612747
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.3044594065545043
          powers: {beta: 4, aileron: 1}
        - coefficient: 370.6059234475329
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.14554925024490478
          powers: {aileron: 1}
        - coefficient: -23.47668579700584
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 1946.7688218985927
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.21434657322319234
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.3324981865954751
          powers: {beta: 2, aileron: 1}
        - coefficient: -56.25155410216618
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -409.87706067380753
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 24.39437208439524
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.08902035942696396
          powers: {aileron: 1}
        - coefficient: 45.68261137738444
          powers: {alpha: 3, aileron: 1}
        - coefficient: 66.59415651476444
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.7845194610128661
          powers: {beta: 2, aileron: 1}
        - coefficient: 17.919626753999466
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.9936597148099314
          powers: {beta: 4, aileron: 1}
      - - coefficient: -193.72039725689268
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.027676468079899666
          powers: {aileron: 1}
        - coefficient: 3.3218773223696085
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -85.94629866769968
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.3402493662839054
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.784531578030587
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -37.123417590911906
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -4.385833684843703
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.058930960637848896
          powers: {aileron: 1}
        - coefficient: 4.191600478841099
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2.478801509647308
          powers: {alpha: 2, aileron: 1}
        - coefficient: 240.39679953872303
          powers: {alpha: 3, aileron: 1}
        - coefficient: -709.9297930408434
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 93.35730419143464
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.22775453451624353
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.3123005565784844
          powers: {aileron: 1}
        - coefficient: 108.06058020371258
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 3.8431599660079785
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1650.0498752929363
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -2081.119059603206
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.2247857003482239
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.5012537368410876
          powers: {alpha: 1, aileron: 1}
        - coefficient: 18.722111473569278
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: 14.520726794301442
          powers: {beta: 4, aileron: 1}
        - coefficient: 51.56060983132306
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 0.7129477275324498
          powers: {alpha: 1, aileron: 1}
        - coefficient: 261.12015407850896
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.08712058034228488
          powers: {aileron: 1}
        - coefficient: -4.421129790011236
          powers: {beta: 2, aileron: 1}
      - - coefficient: 843.1049566139995
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 19.941906147431133
          powers: {beta: 4, aileron: 1}
        - coefficient: -4.886638404441931
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.2859203342004778
          powers: {aileron: 1}
        - coefficient: 0.5884173201967192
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
      - - coefficient: -0.13922018642692793
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.09683568741219882
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.03973663260597958
          powers: {beta: 1, aileron: 1}
        - coefficient: 1.2115137607816622
          powers: {alpha: 1, beta: 1, aileron: 1}
      - []
      - []
      - - coefficient: -0.05884774956016874
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.11858867733686078
          powers: {beta: 3, aileron: 1}
      - - coefficient: 21.05681761319072
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -1.2030268080541084
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2.053912073237504
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.30421317090075634
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.42001907826962903
          powers: {beta: 3, aileron: 1}
      - - coefficient: 8.639007342136686
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.7361420851275853
          powers: {beta: 1, aileron: 1}
        - coefficient: -7.697611888152998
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
      - - coefficient: 0.13372905452637932
          powers: {aileron: 1}
        - coefficient: -0.7559451115589723
          powers: {beta: 2, aileron: 1}
        - coefficient: 12.613119018107904
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -113.8016633403116
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 0.05536373710045953
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.06166873369330362
          powers: {aileron: 1}
        - coefficient: 1253.2498263875195
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.11053316060972035
          powers: {beta: 2, aileron: 1}
        - coefficient: 80.05931756790388
          powers: {alpha: 3, aileron: 1}
        - coefficient: -3275.944373920278
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 0.05250532259178503
          powers: {aileron: 1}
        - coefficient: -40.12971027069242
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 0.15425360635783344
          powers: {beta: 2, aileron: 1}
      - - coefficient: -8.93274010025019
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 2690.731526681287
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.035618350279704815
          powers: {aileron: 1}
        - coefficient: -0.1772270616983973
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.354807962257456
          powers: {beta: 2, aileron: 1}
        - coefficient: -6.1784451034477454
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 1.5020288213588509
          powers: {alpha: 1, aileron: 1}
        - coefficient: -2.8295619830145378
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.07510857169002368
          powers: {aileron: 1}
        - coefficient: -0.3148775994501034
          powers: {beta: 2, aileron: 1}
        - coefficient: -195.13301348904275
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 0.37355541189205343
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.1640791430440101
          powers: {aileron: 1}
        - coefficient: 1.0833060733151558
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.7466653206785843
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.771977506206249
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -329.4183264783946
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -2.105664299481133
          powers: {alpha: 1, aileron: 1}
        - coefficient: 103.42826888009267
          powers: {alpha: 3, aileron: 1}
        - coefficient: -6.677822287269006
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.5959272636430913
          powers: {alpha: 1, aileron: 1}
        - coefficient: -146.46988146076941
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.5859466219731707
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.04819187952359342
          powers: {aileron: 1}
        - coefficient: 450.42762526379283
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 6.086761801910718
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1495.6510866647593
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.4843844028210579
          powers: {alpha: 2, aileron: 1}
        - coefficient: 80.35070641831864
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 69.96757419210267
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -367.38134784780436
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 112.72486316345284
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -4.817703906462976
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.12365265407219193
          powers: {aileron: 1}
        - coefficient: 14.003211127908155
          powers: {beta: 4, aileron: 1}
      - - coefficient: -298.4108896367935
          powers: {alpha: 3, aileron: 1}
        - coefficient: -6.521462328602156
          powers: {alpha: 1, aileron: 1}
        - coefficient: -8.461134958063827
          powers: {beta: 2, aileron: 1}
        - coefficient: -317.0583063904504
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -72.73186386134299
          powers: {alpha: 2, aileron: 1}
        - coefficient: 22.393615712432474
          powers: {beta: 4, aileron: 1}
        - coefficient: -22.349298975650715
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
      - - coefficient: -0.13372905452637932
          powers: {aileron: 1}
        - coefficient: 0.7559451115589723
          powers: {beta: 2, aileron: 1}
        - coefficient: -12.613119018107904
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 113.8016633403116
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -0.05536373710045953
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -0.06166873369330362
          powers: {aileron: 1}
        - coefficient: -1253.2498263875195
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.11053316060972035
          powers: {beta: 2, aileron: 1}
        - coefficient: -80.05931756790388
          powers: {alpha: 3, aileron: 1}
        - coefficient: 3275.944373920278
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -0.05250532259178503
          powers: {aileron: 1}
        - coefficient: 40.12971027069242
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -0.15425360635783344
          powers: {beta: 2, aileron: 1}
      - - coefficient: 8.93274010025019
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -2690.731526681287
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.035618350279704815
          powers: {aileron: 1}
        - coefficient: 0.1772270616983973
          powers: {beta: 4, aileron: 1}
      - - coefficient: 0.354807962257456
          powers: {beta: 2, aileron: 1}
        - coefficient: 6.1784451034477454
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -1.5020288213588509
          powers: {alpha: 1, aileron: 1}
        - coefficient: 2.8295619830145378
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.07510857169002368
          powers: {aileron: 1}
        - coefficient: 0.3148775994501034
          powers: {beta: 2, aileron: 1}
        - coefficient: 195.13301348904275
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -0.37355541189205343
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.1640791430440101
          powers: {aileron: 1}
        - coefficient: -1.0833060733151558
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.7466653206785843
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.771977506206249
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 329.4183264783946
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 2.105664299481133
          powers: {alpha: 1, aileron: 1}
        - coefficient: -103.42826888009267
          powers: {alpha: 3, aileron: 1}
        - coefficient: 6.677822287269006
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.5959272636430913
          powers: {alpha: 1, aileron: 1}
        - coefficient: 146.46988146076941
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.5859466219731707
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.04819187952359342
          powers: {aileron: 1}
        - coefficient: -450.42762526379283
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -6.086761801910718
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1495.6510866647593
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.4843844028210579
          powers: {alpha: 2, aileron: 1}
        - coefficient: -80.35070641831864
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -69.96757419210267
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 367.38134784780436
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -112.72486316345284
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 4.817703906462976
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.12365265407219193
          powers: {aileron: 1}
        - coefficient: -14.003211127908155
          powers: {beta: 4, aileron: 1}
      - - coefficient: 298.4108896367935
          powers: {alpha: 3, aileron: 1}
        - coefficient: 6.521462328602156
          powers: {alpha: 1, aileron: 1}
        - coefficient: 8.461134958063827
          powers: {beta: 2, aileron: 1}
        - coefficient: 317.0583063904504
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 72.73186386134299
          powers: {alpha: 2, aileron: 1}
        - coefficient: -22.393615712432474
          powers: {beta: 4, aileron: 1}
        - coefficient: 22.349298975650715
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
      - coefficient: -31.96114004836693
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -40.74937441346419
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 46.39479678851839
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 55.70847571605589
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -30.988199720751208
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: 6.119977677847023
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 9.832589422743423
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 95.64661108738831
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -68.0852073724228
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: 4.738934168530266
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: -131.3535091340171
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 87.84510829471002
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -3.231576579559306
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
      - coefficient: -5.883477468633047
        powers: {alpha: 7, rudder: 1}
      - coefficient: 297.67125245290913
        powers: {alpha: 5, beta: 6, rudder: 1}
      - coefficient: -0.41829882788808986
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -0.3065398437087915
        powers: {alpha: 1, rudder: 1}
      - coefficient: 34.79559919651073
        powers: {alpha: 6, rudder: 1}
      - coefficient: -35.930915195412176
        powers: {alpha: 3, rudder: 1}
      - coefficient: -45.754152786969584
        powers: {alpha: 2, beta: 6, rudder: 1}
      - coefficient: 208.18607925394926
        powers: {alpha: 3, beta: 6, rudder: 1}
      - coefficient: -83.9803441515123
        powers: {alpha: 6, beta: 6, rudder: 1}
      - coefficient: 1.078492094370269
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: -0.14396329357398002
        powers: {beta: 2, rudder: 1}
      - coefficient: 0.6715467524180677
        powers: {beta: 6, rudder: 1}
      - coefficient: -377.6650407204192
        powers: {alpha: 4, beta: 6, rudder: 1}
      - coefficient: 74.4451016692397
        powers: {alpha: 4, rudder: 1}
      - coefficient: 7.689672300345033
        powers: {alpha: 2, rudder: 1}
      - coefficient: -74.53693285138885
        powers: {alpha: 5, rudder: 1}
      - coefficient: -0.03759610852329684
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
      - coefficient: 5.883477468633047
        powers: {alpha: 7, rudder: 1}
      - coefficient: -297.67125245290913
        powers: {alpha: 5, beta: 6, rudder: 1}
      - coefficient: 0.41829882788808986
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 0.3065398437087915
        powers: {alpha: 1, rudder: 1}
      - coefficient: -34.79559919651073
        powers: {alpha: 6, rudder: 1}
      - coefficient: 35.930915195412176
        powers: {alpha: 3, rudder: 1}
      - coefficient: 45.754152786969584
        powers: {alpha: 2, beta: 6, rudder: 1}
      - coefficient: -208.18607925394926
        powers: {alpha: 3, beta: 6, rudder: 1}
      - coefficient: 83.9803441515123
        powers: {alpha: 6, beta: 6, rudder: 1}
      - coefficient: -1.078492094370269
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.14396329357398002
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.6715467524180677
        powers: {beta: 6, rudder: 1}
      - coefficient: 377.6650407204192
        powers: {alpha: 4, beta: 6, rudder: 1}
      - coefficient: -74.4451016692397
        powers: {alpha: 4, rudder: 1}
      - coefficient: -7.689672300345033
        powers: {alpha: 2, rudder: 1}
      - coefficient: 74.53693285138885
        powers: {alpha: 5, rudder: 1}
      - coefficient: 0.03759610852329684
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
      - - coefficient: -0.10621917287571674
          powers: {beta: 3, rudder: 1}
      - []
      - []
      - - coefficient: 0.03768660357223315
          powers: {beta: 1, rudder: 1}
      - []
      - []
      - []
      - - coefficient: 18.999140209086665
          powers: {alpha: 1, beta: 5, rudder: 1}
        - coefficient: 156.2945153102277
          powers: {alpha: 2, beta: 5, rudder: 1}
        - coefficient: 25.28473266588754
          powers: {alpha: 2, beta: 1, rudder: 1}
        - coefficient: -137.8094780341446
          powers: {alpha: 2, beta: 3, rudder: 1}
        - coefficient: 2.17677183831997
          powers: {alpha: 1, beta: 1, rudder: 1}
        - coefficient: -14.470630427344787
          powers: {alpha: 1, beta: 3, rudder: 1}
      - - coefficient: 7.064635438834213
          powers: {beta: 5, rudder: 1}
        - coefficient: 1.7352225142920574
          powers: {beta: 1, rudder: 1}
        - coefficient: -7.550391653038183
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
      - - coefficient: 0.11964278888976415
          powers: {alpha: 1, rudder: 1}
      - []
      - - coefficient: -0.02994342761370216
          powers: {alpha: 1, rudder: 1}
      - - coefficient: -0.019010457187256382
          powers: {rudder: 1}
      - []
      - - coefficient: 1.6078335126102101
          powers: {alpha: 2, rudder: 1}
      - - coefficient: -0.016755024062226523
          powers: {rudder: 1}
      - - coefficient: -0.027752410871904394
          powers: {rudder: 1}
      - []
      - - coefficient: -1.1084877138583882
          powers: {beta: 6, rudder: 1}
        - coefficient: 0.11950600457657251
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
      - - coefficient: -0.11964278888976415
          powers: {alpha: 1, rudder: 1}
      - []
      - - coefficient: 0.02994342761370216
          powers: {alpha: 1, rudder: 1}
      - - coefficient: 0.019010457187256382
          powers: {rudder: 1}
      - []
      - - coefficient: -1.6078335126102101
          powers: {alpha: 2, rudder: 1}
      - - coefficient: 0.016755024062226523
          powers: {rudder: 1}
      - - coefficient: 0.027752410871904394
          powers: {rudder: 1}
      - []
      - - coefficient: 1.1084877138583882
          powers: {beta: 6, rudder: 1}
        - coefficient: -0.11950600457657251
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
      - - coefficient: -24.904966372671804
          powers: {q_hat: 1}
        - coefficient: 23198813.206428356
          powers: {q_hat: 4}
        - coefficient: -12095.23007387584
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 2282.6183410587123
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 4201.7737890382705
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: -25.98973500263448
          powers: {q_hat: 1}
        - coefficient: -143.68034819412316
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 33586935.45283411
          powers: {q_hat: 4}
        - coefficient: -2282.333688157243
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -59267750858244.66
          powers: {alpha: 2, q_hat: 6}
        - coefficient: -109919539.78400576
          powers: {alpha: 1, q_hat: 4}
      - - coefficient: -48.925086057434974
          powers: {q_hat: 1}
        - coefficient: -52.42243995201513
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2526.4558381716083
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -9895.682115153988
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 226.8660510831265
          powers: {q_hat: 2}
        - coefficient: 1977631983.6597798
          powers: {alpha: 2, q_hat: 4}
      - - coefficient: -45.69898444499793
          powers: {q_hat: 1}
        - coefficient: 99.3082722739649
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -346.5760851239431
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 11095.87886845556
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -34.950634714838436
          powers: {q_hat: 1}
        - coefficient: 90.08639208034562
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 21963.4812081918
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 3154.0008233498584
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -534.2831434156394
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 75.8898630798918
          powers: {q_hat: 2}
      - - coefficient: -32.7847186212593
          powers: {q_hat: 1}
        - coefficient: 1907.5485361872938
          powers: {q_hat: 2}
        - coefficient: 5389.705928124531
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -27381.529116761554
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 63.346395343697104
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -35.15334274451746
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -38.15576527365168
          powers: {q_hat: 1}
        - coefficient: 1529.3951216126313
          powers: {q_hat: 2}
        - coefficient: -14.604834246839788
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -833.7124036114737
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 55.52654011455502
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -39.853084022197926
          powers: {q_hat: 1}
        - coefficient: 1137.2294825367694
          powers: {q_hat: 2}
        - coefficient: 156.87218140751992
          powers: {alpha: 1, q_hat: 2}
      - - coefficient: -39.836841563927905
          powers: {q_hat: 1}
        - coefficient: 1144.4270984604764
          powers: {q_hat: 2}
      - - coefficient: -39.83878797620564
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
      - - coefficient: -0.1023357416978869
          powers: {beta: 1}
        - coefficient: 0.15403295314130813
          powers: {beta: 3}
        - coefficient: -0.2507089510091031
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.14237660425678308
          powers: {beta: 1}
        - coefficient: 0.16089645158508187
          powers: {beta: 3}
        - coefficient: 0.04895811943059511
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.8047639338293869
          powers: {alpha: 2, beta: 1}
        - coefficient: -4.555928585526559
          powers: {alpha: 2, beta: 5}
        - coefficient: 1.598081236240399
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.18348107570783537
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.056440983077916576
          powers: {alpha: 1, beta: 5}
        - coefficient: 9.647012576044595
          powers: {alpha: 3, beta: 1}
        - coefficient: -30.47391285649299
          powers: {alpha: 3, beta: 5}
      - - coefficient: -0.14672658813652648
          powers: {beta: 1}
        - coefficient: 0.322510522418173
          powers: {beta: 3}
        - coefficient: 0.7746773276823252
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.1894992467101107
          powers: {alpha: 1, beta: 3}
        - coefficient: 11.655034078803642
          powers: {alpha: 2, beta: 1}
        - coefficient: 71.15789845494976
          powers: {alpha: 2, beta: 5}
        - coefficient: -0.35983522952430497
          powers: {beta: 5}
        - coefficient: -59.12680231866026
          powers: {alpha: 2, beta: 3}
        - coefficient: -10.52163504687233
          powers: {alpha: 3, beta: 1}
        - coefficient: -237.83176540036536
          powers: {alpha: 3, beta: 3}
        - coefficient: -3.509057272703413
          powers: {alpha: 1, beta: 5}
        - coefficient: 526.1625882755957
          powers: {alpha: 3, beta: 5}
        - coefficient: -8.651669652667942e-17
          powers: {beta: 2}
        - coefficient: 1.9629596530745698e-16
          powers: {beta: 4}
      - - coefficient: -0.01316381507353875
          powers: {beta: 3}
        - coefficient: -0.030580104459078567
          powers: {beta: 1}
        - coefficient: -8.124345855307277
          powers: {alpha: 2, beta: 1}
        - coefficient: 0.38704923413960163
          powers: {alpha: 1, beta: 1}
        - coefficient: -1.3066228900953445
          powers: {alpha: 1, beta: 3}
        - coefficient: 30.817988502395025
          powers: {alpha: 2, beta: 3}
        - coefficient: 1.084764646210121
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.1713251654930132
          powers: {beta: 5}
        - coefficient: -28.264395237123562
          powers: {alpha: 2, beta: 5}
        - coefficient: 88.04839593080493
          powers: {alpha: 3, beta: 3}
        - coefficient: -50.29993677267355
          powers: {alpha: 3, beta: 1}
      - - coefficient: -0.27594581062528745
          powers: {beta: 3}
        - coefficient: 186.81618605632488
          powers: {alpha: 3, beta: 5}
        - coefficient: 3.6449433630980654
          powers: {alpha: 2, beta: 1}
        - coefficient: 29.727395274141415
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.12692865477933
          powers: {beta: 5}
        - coefficient: -84.83938288083114
          powers: {alpha: 3, beta: 3}
        - coefficient: -2.095992699455786
          powers: {alpha: 1, beta: 3}
        - coefficient: 3.2741482217987925
          powers: {alpha: 1, beta: 5}
        - coefficient: -23.59152605886443
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.008509683780808018
          powers: {beta: 1}
      - - coefficient: -0.04731389113044349
          powers: {beta: 1}
        - coefficient: -0.6304202340076024
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.3168516778080334
          powers: {beta: 3}
        - coefficient: 0.9127999003186003
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.2967099994589502
          powers: {beta: 5}
        - coefficient: -1.7996039652901596
          powers: {alpha: 2, beta: 1}
        - coefficient: 27.01472497289011
          powers: {alpha: 3, beta: 1}
        - coefficient: 146.1597079505899
          powers: {alpha: 3, beta: 5}
        - coefficient: 16.36160373594215
          powers: {alpha: 2, beta: 3}
        - coefficient: -22.86050771139656
          powers: {alpha: 2, beta: 5}
        - coefficient: -118.63876337581183
          powers: {alpha: 3, beta: 3}
      - - coefficient: -0.13199616009605036
          powers: {beta: 1}
        - coefficient: -0.3013346235944413
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.07368791378507998
          powers: {beta: 3}
        - coefficient: 1.1343561747918671
          powers: {alpha: 1, beta: 3}
        - coefficient: 0.7829660265670738
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.834519851894264
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.08611119974815
          powers: {beta: 5}
        - coefficient: -1.164340914197651
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.7585879269422068
          powers: {alpha: 3, beta: 1}
      - - coefficient: -0.1598341084150181
          powers: {beta: 1}
        - coefficient: -0.048290762083517146
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.17099629907497385
          powers: {beta: 1}
        - coefficient: -0.03147597941455515
          powers: {alpha: 1, beta: 1}
      - - coefficient: -0.17573094682224918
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
      - - coefficient: -0.03395192123296766
          powers: {aileron: 1}
        - coefficient: 2.173417726773064
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.30412015358886846
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.009135486831869856
          powers: {aileron: 1}
      - - coefficient: 6.27584497059334
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.1292402298251762
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 2.0604008449479343
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.023506425871494603
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.003125394253272927
          powers: {aileron: 1}
      - - coefficient: 0.03144991501421233
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.003907039973118132
          powers: {aileron: 1}
        - coefficient: -0.08371974433246349
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 0.05029179635248024
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.11835988901776495
          powers: {beta: 6, aileron: 1}
      - - coefficient: -47.16473460134489
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.12387204303463116
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -2.4520352457172145
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.17620928144678452
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.7916324870374526
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.06223378606647444
          powers: {aileron: 1}
        - coefficient: -0.6391907666090079
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.023916994226714734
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
      - - coefficient: -0.8301450456589516
          powers: {beta: 5, aileron: 1}
        - coefficient: 5.472296202442894
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 39.76783009743511
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: -33.83567979320618
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2.205640968154672
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.11634042829289139
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.2534846848235702
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -0.0998731583674034
          powers: {beta: 3, aileron: 1}
        - coefficient: -680.4578118372781
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -4.460374376345921
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 1.4419472364456398
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.25399403174358404
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.17381883410642288
          powers: {beta: 5, aileron: 1}
        - coefficient: 72.81823118829463
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -16.341984686670738
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -131.2352646076268
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 12.089436077702153
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.6637779614010079
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.791349760686273
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.4830696126954909
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.11364859968280397
          powers: {beta: 3, aileron: 1}
        - coefficient: -8.864832238916858
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -797.8602773508848
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.08313513649794808
          powers: {beta: 5, aileron: 1}
        - coefficient: 18.868811006614763
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -1.5085828487569517
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.18597155577645227
          powers: {beta: 1, aileron: 1}
        - coefficient: 99.5883074676991
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 0.6930107364096444
          powers: {beta: 3, aileron: 1}
        - coefficient: -245.12719004565346
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -20.43966418429481
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 192.01636995816452
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.6255539770510238
          powers: {beta: 5, aileron: 1}
      - - coefficient: 176.9532724297826
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 44.91500935454527
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 1234.8691167430243
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -0.11110564882509817
          powers: {beta: 1, aileron: 1}
        - coefficient: 0.529458937711645
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3138.815321225634
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1.4848514322314947
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -121.81397838069228
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 1.642665702346324
          powers: {beta: 1, aileron: 1}
        - coefficient: 13.274416788050097
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -3.860053809720631
          powers: {beta: 3, aileron: 1}
        - coefficient: -15.625122650203183
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -40.636445326170794
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -178.20953760664037
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 3.381287180580646
          powers: {beta: 5, aileron: 1}
        - coefficient: 232.50975637370775
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: 4.8012353391848155
          powers: {beta: 1, aileron: 1}
        - coefficient: 115.24399396465442
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 13.201265157715499
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -4.689468278954851
          powers: {beta: 3, aileron: 1}
        - coefficient: 906.2472370304373
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -5.661037806486088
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
      - - coefficient: 0.8301450456589516
          powers: {beta: 5, aileron: 1}
        - coefficient: -5.472296202442894
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -39.76783009743511
          powers: {alpha: 3, beta: 1, aileron: 1}
      - - coefficient: 33.83567979320618
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -2.205640968154672
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.11634042829289139
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.2534846848235702
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: 0.0998731583674034
          powers: {beta: 3, aileron: 1}
        - coefficient: 680.4578118372781
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 4.460374376345921
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -1.4419472364456398
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -0.25399403174358404
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.17381883410642288
          powers: {beta: 5, aileron: 1}
        - coefficient: -72.81823118829463
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 16.341984686670738
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 131.2352646076268
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -12.089436077702153
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.6637779614010079
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.791349760686273
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.4830696126954909
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.11364859968280397
          powers: {beta: 3, aileron: 1}
        - coefficient: 8.864832238916858
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 797.8602773508848
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.08313513649794808
          powers: {beta: 5, aileron: 1}
        - coefficient: -18.868811006614763
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 1.5085828487569517
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.18597155577645227
          powers: {beta: 1, aileron: 1}
        - coefficient: -99.5883074676991
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -0.6930107364096444
          powers: {beta: 3, aileron: 1}
        - coefficient: 245.12719004565346
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 20.43966418429481
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -192.01636995816452
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.6255539770510238
          powers: {beta: 5, aileron: 1}
      - - coefficient: -176.9532724297826
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -44.91500935454527
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -1234.8691167430243
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 0.11110564882509817
          powers: {beta: 1, aileron: 1}
        - coefficient: -0.529458937711645
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 3138.815321225634
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1.4848514322314947
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 121.81397838069228
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -1.642665702346324
          powers: {beta: 1, aileron: 1}
        - coefficient: -13.274416788050097
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 3.860053809720631
          powers: {beta: 3, aileron: 1}
        - coefficient: 15.625122650203183
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 40.636445326170794
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 178.20953760664037
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -3.381287180580646
          powers: {beta: 5, aileron: 1}
        - coefficient: -232.50975637370775
          powers: {alpha: 2, beta: 5, aileron: 1}
      - - coefficient: -4.8012353391848155
          powers: {beta: 1, aileron: 1}
        - coefficient: -115.24399396465442
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -13.201265157715499
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 4.689468278954851
          powers: {beta: 3, aileron: 1}
        - coefficient: -906.2472370304373
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 5.661037806486088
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
      - coefficient: -0.06150239013908565
        powers: {aileron: 1}
      - coefficient: 0.3443595356703244
        powers: {alpha: 3, beta: 2, aileron: 1}
      - coefficient: -1.1627792215354562
        powers: {alpha: 7, aileron: 1}
      - coefficient: -0.13162816616877354
        powers: {alpha: 1, aileron: 1}
      - coefficient: 6.066917434235347
        powers: {alpha: 6, aileron: 1}
      - coefficient: -0.7487560472133228
        powers: {alpha: 7, beta: 2, aileron: 1}
      - coefficient: 0.03449273707146645
        powers: {beta: 2, aileron: 1}
      - coefficient: 1.789180942856626
        powers: {alpha: 2, aileron: 1}
      - coefficient: -2.02838527342457
        powers: {alpha: 5, beta: 2, aileron: 1}
      - coefficient: -6.901294489775206
        powers: {alpha: 3, aileron: 1}
      - coefficient: 12.917174997161196
        powers: {alpha: 4, aileron: 1}
      - coefficient: 2.4129248221519406
        powers: {alpha: 6, beta: 2, aileron: 1}
      - coefficient: -12.535487659460658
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
      - coefficient: -57.4100882055455
        powers: {alpha: 6, beta: 1, aileron: 1}
      - coefficient: 271.8024998450177
        powers: {alpha: 4, beta: 3, aileron: 1}
      - coefficient: 16.848457044749484
        powers: {alpha: 7, beta: 1, aileron: 1}
      - coefficient: 64.41620763542113
        powers: {alpha: 5, beta: 1, aileron: 1}
      - coefficient: -24.359221486829455
        powers: {alpha: 4, beta: 1, aileron: 1}
      - coefficient: -276.8401883531062
        powers: {alpha: 4, beta: 5, aileron: 1}
      - coefficient: -93.43725603121275
        powers: {alpha: 7, beta: 3, aileron: 1}
      - coefficient: 559.1906320421103
        powers: {alpha: 5, beta: 5, aileron: 1}
      - coefficient: -46.274999414175326
        powers: {alpha: 3, beta: 3, aileron: 1}
      - coefficient: -3.835760099647188
        powers: {alpha: 1, beta: 5, aileron: 1}
      - coefficient: 353.87273065580905
        powers: {alpha: 6, beta: 3, aileron: 1}
      - coefficient: 111.78560999197292
        powers: {alpha: 7, beta: 5, aileron: 1}
      - coefficient: 31.30240323184667
        powers: {alpha: 2, beta: 5, aileron: 1}
      - coefficient: -481.48151650759655
        powers: {alpha: 5, beta: 3, aileron: 1}
      - coefficient: -4.38420160756653
        powers: {alpha: 2, beta: 3, aileron: 1}
      - coefficient: -421.66622353319883
        powers: {alpha: 6, beta: 5, aileron: 1}
      - coefficient: 0.48866437369877613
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
      - coefficient: 57.4100882055455
        powers: {alpha: 6, beta: 1, aileron: 1}
      - coefficient: -271.8024998450177
        powers: {alpha: 4, beta: 3, aileron: 1}
      - coefficient: -16.848457044749484
        powers: {alpha: 7, beta: 1, aileron: 1}
      - coefficient: -64.41620763542113
        powers: {alpha: 5, beta: 1, aileron: 1}
      - coefficient: 24.359221486829455
        powers: {alpha: 4, beta: 1, aileron: 1}
      - coefficient: 276.8401883531062
        powers: {alpha: 4, beta: 5, aileron: 1}
      - coefficient: 93.43725603121275
        powers: {alpha: 7, beta: 3, aileron: 1}
      - coefficient: -559.1906320421103
        powers: {alpha: 5, beta: 5, aileron: 1}
      - coefficient: 46.274999414175326
        powers: {alpha: 3, beta: 3, aileron: 1}
      - coefficient: 3.835760099647188
        powers: {alpha: 1, beta: 5, aileron: 1}
      - coefficient: -353.87273065580905
        powers: {alpha: 6, beta: 3, aileron: 1}
      - coefficient: -111.78560999197292
        powers: {alpha: 7, beta: 5, aileron: 1}
      - coefficient: -31.30240323184667
        powers: {alpha: 2, beta: 5, aileron: 1}
      - coefficient: 481.48151650759655
        powers: {alpha: 5, beta: 3, aileron: 1}
      - coefficient: 4.38420160756653
        powers: {alpha: 2, beta: 3, aileron: 1}
      - coefficient: 421.66622353319883
        powers: {alpha: 6, beta: 5, aileron: 1}
      - coefficient: -0.48866437369877613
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
      hold: rational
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
      hold: rational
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
      hold: rational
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
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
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
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      hold: rational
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
      - - coefficient: -0.34042730582422537
          powers: {p_hat: 1}
      - - coefficient: -0.3558751812341674
          powers: {p_hat: 1}
        - coefficient: 0.5243966709076578
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 8.747201733510446
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 65.10292561385249
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -8.137832410847856e-05
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -0.8700583417254849
          powers: {alpha: 2, p_hat: 7}
        - coefficient: 0.016090026357380414
          powers: {alpha: 2, p_hat: 5}
        - coefficient: 1.0708949022248724e-07
          powers: {p_hat: 3}
        - coefficient: -1.3771815962814889e-05
          powers: {p_hat: 5}
        - coefficient: 0.0005159551590302587
          powers: {p_hat: 7}
      - - coefficient: -35.34948981762671
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 3.709005410990398
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -0.04978277686521715
          powers: {p_hat: 1}
        - coefficient: -380.4165474409644
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 0.005721264316583921
          powers: {p_hat: 7}
        - coefficient: -0.00013757973618385816
          powers: {p_hat: 5}
        - coefficient: 1.0199933655243004e-06
          powers: {p_hat: 3}
        - coefficient: -0.00020226296537530038
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 0.9290295116988156
          powers: {alpha: 2, p_hat: 7}
        - coefficient: -0.0005769010577107297
          powers: {alpha: 3, p_hat: 3}
      - - coefficient: -0.09996164448522428
          powers: {p_hat: 1}
        - coefficient: -1.501718685080044
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 97.73406535442055
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -13.767710614254938
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -1.1969462713195372e-05
          powers: {p_hat: 5}
        - coefficient: 9.119331605802682e-08
          powers: {p_hat: 3}
        - coefficient: 0.0005018933586627474
          powers: {p_hat: 7}
        - coefficient: -0.000245907305564085
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 0.04617009204418317
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -2.331456180156847
          powers: {alpha: 2, p_hat: 7}
      - - coefficient: -0.2411624611792217
          powers: {p_hat: 1}
        - coefficient: 16.26954428694186
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -109.14525946801196
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -64.87525647978275
          powers: {alpha: 3, p_hat: 2}
        - coefficient: -3.949753056191499
          powers: {alpha: 2, p_hat: 2}
      - - coefficient: -0.14372075522628877
          powers: {p_hat: 1}
        - coefficient: 0.3228502163656805
          powers: {p_hat: 2}
        - coefficient: 1.6081319179916442
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -3265561.526106757
          powers: {alpha: 1, p_hat: 7}
        - coefficient: 3.267158404190007
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -12.238831637750955
          powers: {p_hat: 3}
        - coefficient: 847.0961804631507
          powers: {p_hat: 5}
        - coefficient: -773.6290952869001
          powers: {alpha: 2, p_hat: 3}
        - coefficient: -641.3747550775186
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 82287.07823421845
          powers: {alpha: 1, p_hat: 5}
      - - coefficient: -67.6860718507194
          powers: {p_hat: 3}
        - coefficient: 4216.844668035892
          powers: {p_hat: 5}
        - coefficient: 14428.867680162746
          powers: {alpha: 1, p_hat: 5}
        - coefficient: 0.5481743700935281
          powers: {p_hat: 2}
        - coefficient: 0.04869507540138133
          powers: {p_hat: 1}
        - coefficient: 289878.2534705703
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -10.07098108093137
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -22527547.39484531
          powers: {alpha: 2, p_hat: 7}
        - coefficient: 0.7326523443328711
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -249.80130937179206
          powers: {alpha: 1, p_hat: 3}
      - - coefficient: -115.12122491982468
          powers: {p_hat: 3}
        - coefficient: 0.6033956424666016
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 0.22874733607622041
          powers: {p_hat: 1}
        - coefficient: 12481.298112431099
          powers: {p_hat: 5}
        - coefficient: 0.17702015359255036
          powers: {p_hat: 2}
        - coefficient: -0.39101009960731026
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -443332.6462597492
          powers: {p_hat: 7}
        - coefficient: 583.7939452729574
          powers: {alpha: 3, p_hat: 3}
        - coefficient: -42.8070858522843
          powers: {alpha: 2, p_hat: 3}
      - - coefficient: 0.5576898872541636
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 0.4008166121317764
          powers: {p_hat: 1}
        - coefficient: -124.5975577749747
          powers: {p_hat: 3}
        - coefficient: 12847.97092788156
          powers: {p_hat: 5}
        - coefficient: -441032.9268395632
          powers: {p_hat: 7}
        - coefficient: -0.4714262241060187
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -10.185776138475081
          powers: {alpha: 1, p_hat: 3}
      - - coefficient: 0.5269664401133498
          powers: {p_hat: 1}
        - coefficient: -138.85500140849217
          powers: {p_hat: 3}
        - coefficient: 14402.055483224814
          powers: {p_hat: 5}
        - coefficient: -1.688350703932258
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -495845.02904398204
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
      - - coefficient: 1.5585534885384484
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.13071403180855887
          powers: {r_hat: 1}
        - coefficient: 0.8218353422211864
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -8.849971925320757
          powers: {alpha: 2, r_hat: 1}
      - - coefficient: 0.33667347022237104
          powers: {r_hat: 1}
        - coefficient: 1.3960744706003936
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -15.958505041576759
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -149.99598075445115
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 0.005545389597210262
          powers: {r_hat: 7}
        - coefficient: -0.0001286227975182928
          powers: {r_hat: 5}
        - coefficient: -0.0005405124677252823
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 0.07921884662000456
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -3.4154196217546695
          powers: {alpha: 2, r_hat: 7}
        - coefficient: 8.776013571111235e-07
          powers: {r_hat: 3}
      - - coefficient: 0.38449680074082043
          powers: {r_hat: 1}
        - coefficient: 0.24645759453965144
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: 0.4379985288995606
          powers: {r_hat: 1}
        - coefficient: -1.4097773940416618
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 0.16938167079400823
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 18120.972730257257
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -2000142.0927943871
          powers: {alpha: 3, r_hat: 5}
        - coefficient: -61.48865944412782
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -30391041.662897572
          powers: {alpha: 3, r_hat: 7}
        - coefficient: -332159.2936618629
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 8559005.247924825
          powers: {alpha: 2, r_hat: 7}
        - coefficient: 2145.8988722182607
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: 0.19042979320134468
          powers: {r_hat: 1}
        - coefficient: -2.263579159422823
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 895312637.76411
          powers: {alpha: 3, r_hat: 7}
        - coefficient: 523.0548786200897
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -36493.770896374626
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -5072.987508637815
          powers: {r_hat: 5}
        - coefficient: 77242.23675011062
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -18744141.854507197
          powers: {alpha: 3, r_hat: 5}
        - coefficient: 199854.2324341156
          powers: {r_hat: 7}
        - coefficient: 37.31926896300086
          powers: {r_hat: 3}
      - - coefficient: 9133.128143249822
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -1.0466811989360716
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 119323.31981889525
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 6795727.809338361
          powers: {alpha: 1, r_hat: 7}
        - coefficient: 614.3211109445105
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -1158.4852930241993
          powers: {alpha: 2, r_hat: 3}
        - coefficient: 546040.9123369114
          powers: {r_hat: 7}
        - coefficient: 100.38425613296191
          powers: {r_hat: 3}
        - coefficient: -14833.196346426628
          powers: {r_hat: 5}
        - coefficient: -158545.27412890276
          powers: {alpha: 1, r_hat: 5}
      - - coefficient: 91.93567096849434
          powers: {r_hat: 3}
        - coefficient: -916.6565076076531
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -26132398.14674896
          powers: {alpha: 3, r_hat: 7}
        - coefficient: -2.542830733926783
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 0.6223520467924932
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 16471.83195936059
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 1695908.4255008653
          powers: {alpha: 1, r_hat: 7}
        - coefficient: -0.3001750328282512
          powers: {r_hat: 1}
        - coefficient: -25654.792133258536
          powers: {r_hat: 5}
        - coefficient: 1109055.8841052668
          powers: {r_hat: 7}
      - - coefficient: -13.292719852427663
          powers: {r_hat: 3}
        - coefficient: 2379.557291985035
          powers: {alpha: 3, r_hat: 3}
        - coefficient: -481.19029297587537
          powers: {alpha: 2, r_hat: 3}
        - coefficient: -0.2418439934785503
          powers: {r_hat: 1}
        - coefficient: 834073.5038497851
          powers: {alpha: 3, r_hat: 7}
        - coefficient: 9086.814423505839
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 0.004738648688979254
          powers: {alpha: 1, r_hat: 1}
        - coefficient: 0.1314428233216297
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 1168945.3455809024
          powers: {r_hat: 7}
        - coefficient: -23453.158022131065
          powers: {r_hat: 5}
      - - coefficient: -12.535568600867062
          powers: {r_hat: 3}
        - coefficient: -0.24420357109825014
          powers: {r_hat: 1}
        - coefficient: 1183697.513371259
          powers: {r_hat: 7}
        - coefficient: -23675.06361705675
          powers: {r_hat: 5}
        - coefficient: -0.035820493774772956
          powers: {r_hat: 2}
        - coefficient: 7.386219967279219
          powers: {r_hat: 4}
        - coefficient: -364.11725184480514
          powers: {r_hat: 6}
        - coefficient: -1008602.3077253514
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -21915.52606428713
          powers: {alpha: 2, r_hat: 5}
        - coefficient: -208152.80103023277
          powers: {alpha: 3, r_hat: 5}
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
      - - coefficient: 1.4956661572493826
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.3128076454182343
          powers: {}
        - coefficient: -1.7588210311998478
          powers: {alpha: 1}
        - coefficient: -0.9902904738581232
          powers: {beta: 2}
        - coefficient: 0.606674005786446
          powers: {beta: 4}
        - coefficient: -0.8245479971308642
          powers: {alpha: 2}
        - coefficient: 3.1814798773619786
          powers: {alpha: 1, beta: 4}
        - coefficient: -23.80216941114657
          powers: {alpha: 3}
        - coefficient: -0.038342010709025924
          powers: {beta: 6}
        - coefficient: 834.9779786814473
          powers: {alpha: 3, beta: 2}
        - coefficient: -96.56302004837417
          powers: {alpha: 2, beta: 2}
        - coefficient: 277.3367681495483
          powers: {alpha: 3, beta: 4}
        - coefficient: -111.50694183476611
          powers: {alpha: 2, beta: 4}
        - coefficient: -0.44557986348123674
          powers: {alpha: 1, beta: 6}
      - - coefficient: -1.6246678980270446
          powers: {alpha: 1}
        - coefficient: -1.0854503095593153
          powers: {beta: 2}
        - coefficient: 0.04505496064869116
          powers: {}
        - coefficient: 0.7086691681779472
          powers: {beta: 4}
        - coefficient: 2.932927289889335
          powers: {alpha: 2}
        - coefficient: -0.4421369106702179
          powers: {alpha: 1, beta: 2}
        - coefficient: 1.0827642918864129
          powers: {alpha: 1, beta: 4}
        - coefficient: -20.111764356312563
          powers: {alpha: 2, beta: 2}
        - coefficient: 57.67523518823101
          powers: {alpha: 2, beta: 4}
        - coefficient: 12.10996077809159
          powers: {alpha: 3}
        - coefficient: -420.54149483680493
          powers: {alpha: 3, beta: 2}
        - coefficient: -14.103056052905158
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.05083720802476972
          powers: {beta: 6}
        - coefficient: -74.42471136509812
          powers: {alpha: 3, beta: 6}
      - - coefficient: -1.7094378149829292
          powers: {beta: 2}
        - coefficient: -0.9524003140836514
          powers: {alpha: 1}
        - coefficient: -0.09619084692062704
          powers: {}
        - coefficient: 1.903253143064344
          powers: {beta: 4}
        - coefficient: -0.9008419057001609
          powers: {alpha: 2}
        - coefficient: -1.3750105263617893
          powers: {alpha: 1, beta: 6}
        - coefficient: -76.8225747534559
          powers: {alpha: 2, beta: 2}
        - coefficient: 18.278579128624877
          powers: {alpha: 3}
        - coefficient: 175.077135511231
          powers: {alpha: 2, beta: 4}
        - coefficient: -1183.6377240133702
          powers: {alpha: 3, beta: 2}
        - coefficient: -12.194594135672867
          powers: {alpha: 1, beta: 2}
        - coefficient: -0.12003417388376535
          powers: {beta: 6}
        - coefficient: 22.838315803989993
          powers: {alpha: 1, beta: 4}
        - coefficient: 2576.350163519494
          powers: {alpha: 3, beta: 4}
      - - coefficient: -0.3745808946710993
          powers: {}
        - coefficient: -3.1447208380069274
          powers: {alpha: 1}
        - coefficient: -1.2242663031955054
          powers: {beta: 2}
        - coefficient: 15.117002589916602
          powers: {alpha: 1, beta: 2}
        - coefficient: 1.612427047800286
          powers: {beta: 4}
        - coefficient: -34.1560987899669
          powers: {alpha: 3}
        - coefficient: -20.70015219359632
          powers: {alpha: 1, beta: 4}
        - coefficient: 11.257099976256399
          powers: {alpha: 2}
        - coefficient: -983.1454206991417
          powers: {alpha: 3, beta: 2}
        - coefficient: 38.27646618013354
          powers: {alpha: 2, beta: 2}
        - coefficient: -125.61488479528238
          powers: {alpha: 2, beta: 4}
        - coefficient: 2232.390104111273
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.10105284899923637
          powers: {beta: 6}
        - coefficient: 0.8527615540362953
          powers: {alpha: 1, beta: 6}
      - - coefficient: -0.5988153825867795
          powers: {}
        - coefficient: -1.6732531468171778
          powers: {alpha: 1}
        - coefficient: -0.3777106854914121
          powers: {beta: 2}
        - coefficient: 9.095530740270016
          powers: {alpha: 2}
        - coefficient: 7.706955968238905
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.4425389512113079
          powers: {beta: 4}
        - coefficient: -11.419912840456734
          powers: {alpha: 1, beta: 4}
        - coefficient: -130.18147778254192
          powers: {alpha: 2, beta: 2}
        - coefficient: 225.64441547794567
          powers: {alpha: 2, beta: 4}
        - coefficient: -54.98552588279914
          powers: {alpha: 3}
        - coefficient: 0.7709261566689974
          powers: {alpha: 1, beta: 6}
        - coefficient: 1045.899987531019
          powers: {alpha: 3, beta: 2}
        - coefficient: -1970.7347405214953
          powers: {alpha: 3, beta: 4}
        - coefficient: -0.03950513456141123
          powers: {beta: 6}
      - - coefficient: -0.6757805798086322
          powers: {}
        - coefficient: -0.23564150750021667
          powers: {alpha: 1}
        - coefficient: -0.2480211470935877
          powers: {beta: 2}
        - coefficient: 3.117194426627719
          powers: {alpha: 2}
        - coefficient: -19.382738453235675
          powers: {alpha: 3}
        - coefficient: 0.10297884109071158
          powers: {beta: 4}
        - coefficient: 1.0284054624340222
          powers: {alpha: 1, beta: 6}
        - coefficient: 111.36358224481634
          powers: {alpha: 3, beta: 2}
        - coefficient: -15.57898145800551
          powers: {alpha: 2, beta: 2}
        - coefficient: 2.0973703825998857
          powers: {alpha: 2, beta: 5}
        - coefficient: 25.016243502386537
          powers: {alpha: 3, beta: 5}
        - coefficient: -2.0449053964059
          powers: {alpha: 1, beta: 4}
        - coefficient: -122.22991909833178
          powers: {alpha: 3, beta: 6}
        - coefficient: 26.670900278849356
          powers: {alpha: 2, beta: 4}
      - - coefficient: -0.7472320563052239
          powers: {}
        - coefficient: -0.515714982005504
          powers: {alpha: 1}
        - coefficient: -0.19003076090831814
          powers: {beta: 2}
        - coefficient: 0.5487800176944085
          powers: {alpha: 1, beta: 2}
        - coefficient: -1.436602471586815
          powers: {alpha: 2}
        - coefficient: -2.379416254625183
          powers: {alpha: 2, beta: 4}
        - coefficient: -3.258115779297652
          powers: {alpha: 2, beta: 5}
        - coefficient: 13.36276443919
          powers: {alpha: 3}
        - coefficient: -0.42726648137133383
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.08029651260673044
          powers: {beta: 5}
        - coefficient: -35.714596777320644
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.0011978777844507337
          powers: {beta: 4}
        - coefficient: 0.022567636011795005
          powers: {beta: 3}
        - coefficient: 19.123598189620388
          powers: {alpha: 3, beta: 3}
      - - coefficient: -0.8942110865257097
          powers: {}
        - coefficient: -0.991206059084015
          powers: {alpha: 1}
        - coefficient: 0.38525864435533386
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.1326666866210533
          powers: {alpha: 2}
        - coefficient: -0.07087995668004535
          powers: {beta: 2}
        - coefficient: -0.14962106045361828
          powers: {beta: 5}
        - coefficient: -7.231173617629829
          powers: {alpha: 2, beta: 2}
        - coefficient: 26.97321030466192
          powers: {alpha: 3, beta: 2}
        - coefficient: -0.042123360823406945
          powers: {alpha: 1, beta: 1}
        - coefficient: 37.210968974190344
          powers: {alpha: 2, beta: 4}
        - coefficient: -1.583183262203474
          powers: {alpha: 1, beta: 2}
        - coefficient: 14.001111469601764
          powers: {alpha: 3, beta: 4}
        - coefficient: 5.812608957639718
          powers: {alpha: 1, beta: 4}
        - coefficient: 0.1639507716536816
          powers: {beta: 4}
      - - coefficient: -1.1606556077867105
          powers: {}
        - coefficient: -1.453889587061444
          powers: {alpha: 1}
        - coefficient: 2.06148993789945
          powers: {beta: 4}
        - coefficient: 3.4492411788349857
          powers: {alpha: 1, beta: 4}
        - coefficient: 20.28280989602954
          powers: {alpha: 2, beta: 2}
        - coefficient: -0.5215582237700036
          powers: {beta: 2}
        - coefficient: -0.06898026541054894
          powers: {beta: 5}
        - coefficient: 2.8695362975913086
          powers: {alpha: 1, beta: 2}
        - coefficient: -39.322592610100635
          powers: {alpha: 2, beta: 4}
        - coefficient: 10.47951903563193
          powers: {alpha: 3, beta: 3}
        - coefficient: -0.04845448264731743
          powers: {beta: 1}
        - coefficient: 6.320760865515736
          powers: {alpha: 3}
        - coefficient: -0.306368064092992
          powers: {alpha: 2, beta: 1}
        - coefficient: -0.26404113334431767
          powers: {alpha: 1, beta: 1}
      - - coefficient: -1.5021163515274047
          powers: {}
        - coefficient: 2.147795391388988
          powers: {beta: 4}
        - coefficient: -1.9048899478928372
          powers: {alpha: 1}
        - coefficient: 1.742641440449171
          powers: {alpha: 1, beta: 4}
        - coefficient: 6.8801416342641755
          powers: {alpha: 1, beta: 2}
        - coefficient: 0.5439821632000756
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.8054841747220733
          powers: {beta: 2}
        - coefficient: -11.693609680228956
          powers: {alpha: 2, beta: 2}
        - coefficient: -23.9507372274337
          powers: {alpha: 3, beta: 1}
        - coefficient: 58.2319960853666
          powers: {alpha: 2, beta: 4}
        - coefficient: -31.520149856719534
          powers: {alpha: 3}
        - coefficient: -6.380385234959405
          powers: {alpha: 2}
        - coefficient: 69.14365656264293
          powers: {alpha: 3, beta: 2}
        - coefficient: -6.386240121009509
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
      - - coefficient: -0.8461961307195255
          powers: {elevator: 1}
        - coefficient: -249.69757758485355
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 2.5422494581833237
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.2329508457916116
          powers: {alpha: 1, elevator: 1}
        - coefficient: -79.30174383402135
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -5.99521929165216
          powers: {beta: 4, elevator: 1}
        - coefficient: 44.323907162023865
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.1358136693213313
          powers: {beta: 1, elevator: 1}
        - coefficient: -73.43994902077893
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: 110.10409493244488
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.5845135870330405
          powers: {elevator: 1}
        - coefficient: -0.20300221306914815
          powers: {beta: 1, elevator: 1}
        - coefficient: 1.5812311386323656
          powers: {alpha: 1, elevator: 1}
        - coefficient: 2.0259790636214294
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.5218943018586732
          powers: {beta: 5, elevator: 1}
        - coefficient: -5.317196961561809
          powers: {beta: 4, elevator: 1}
        - coefficient: 154.90404178740343
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -5.778136316000228
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 7.847746197468745
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.5603610826316952
          powers: {beta: 3, elevator: 1}
      - - coefficient: -0.3589406955304651
          powers: {elevator: 1}
        - coefficient: -23.50345666874002
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.9242838442206378
          powers: {alpha: 1, elevator: 1}
        - coefficient: 19.985011447727125
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.6401989841730708
          powers: {beta: 5, elevator: 1}
        - coefficient: 64.34036788104828
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -34.921284248447975
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 408.6465526449463
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -1.3796657160813208
          powers: {beta: 4, elevator: 1}
        - coefficient: -123.18621673195038
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.33562502058515226
          powers: {elevator: 1}
        - coefficient: 14.989276914706421
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.1728230999604405
          powers: {beta: 4, elevator: 1}
        - coefficient: -14.831962190297881
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 8.806676896546008
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.896454122214481
          powers: {beta: 2, elevator: 1}
        - coefficient: -1218.1752195156173
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 2078.4928612931953
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.1462886461861751
          powers: {beta: 3, elevator: 1}
        - coefficient: -90.49429756320886
          powers: {alpha: 2, beta: 5, elevator: 1}
      - - coefficient: -0.3234720450456483
          powers: {elevator: 1}
        - coefficient: -1.8620431322126891
          powers: {alpha: 2, elevator: 1}
        - coefficient: 6995.948212634728
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.19781406274053268
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.07273359604836589
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.6136710748717419
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.6945427299561266
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.94797935337199
          powers: {beta: 4, elevator: 1}
        - coefficient: -5.813882998347088
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -2343.628268411767
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.6330289065041713
          powers: {elevator: 1}
        - coefficient: 2.987879659840567
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.3018793980943584
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.048954023382155
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.9717228148095277
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.207047762563011
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.5330529969787599
          powers: {beta: 5, elevator: 1}
        - coefficient: 7.506807083952725
          powers: {alpha: 2, elevator: 1}
        - coefficient: -82.83791456361855
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 6.750554973529144
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.7880865977838114
          powers: {elevator: 1}
        - coefficient: 3.5120072024113727
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.4574974868599157
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.0612149738478571
          powers: {beta: 5, elevator: 1}
        - coefficient: -4.815269884184504
          powers: {beta: 4, elevator: 1}
        - coefficient: -20.244695501600514
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 34.54155064664546
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2.0728502231755983
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -229.64280294329208
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 20.336482897111217
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.8132913183279038
          powers: {elevator: 1}
        - coefficient: -1.6404241823678893
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.45614259396930407
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.534343698970301
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 3.0106809230364164
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2.848480326751926
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.7345129392575905
          powers: {alpha: 1, elevator: 1}
        - coefficient: -25.92708231949671
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.9215654477181285
          powers: {alpha: 2, elevator: 1}
        - coefficient: -1.5931909936302115
          powers: {alpha: 1, beta: 3, elevator: 1}
      - - coefficient: -0.7449302810474554
          powers: {elevator: 1}
        - coefficient: 1.933075389393635
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.7237243538843487
          powers: {beta: 5, elevator: 1}
        - coefficient: -547.4042442268644
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -0.4801860363510264
          powers: {alpha: 1, elevator: 1}
        - coefficient: -53.08353059407962
          powers: {alpha: 3, elevator: 1}
        - coefficient: 16.95382807531246
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 384.49034410061
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.09879098334325111
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.9627234176810422
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.7073272493651216
          powers: {elevator: 1}
        - coefficient: 7.526351525979058
          powers: {beta: 6, elevator: 1}
        - coefficient: -0.7700342665076272
          powers: {beta: 3, elevator: 1}
        - coefficient: 58.07556503522082
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 129.66639191012857
          powers: {alpha: 3, elevator: 1}
        - coefficient: 4.465655523609194
          powers: {alpha: 1, elevator: 1}
        - coefficient: 38.61986405478854
          powers: {alpha: 2, elevator: 1}
        - coefficient: -28.793859528355267
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -17.307958437157055
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -1511.1062692372232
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
      - - coefficient: -0.39655312074492277
          powers: {elevator: 1}
        - coefficient: 12.710214257219299
          powers: {alpha: 3, beta: 1, elevator: 1}
        - coefficient: -3.9111165738241875
          powers: {alpha: 1, elevator: 1}
        - coefficient: -3.648301478259531
          powers: {beta: 2, elevator: 1}
        - coefficient: 72.59369374862132
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 9.101725108505367
          powers: {beta: 4, elevator: 1}
        - coefficient: 29.34956077397942
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -43.62464395042852
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 0.16520364506256807
          powers: {beta: 1, elevator: 1}
        - coefficient: -52.790048224551036
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.9624202892099372
          powers: {elevator: 1}
        - coefficient: -10875.862499706787
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -2.7018993261684257
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.1174399644034207
          powers: {beta: 2, elevator: 1}
        - coefficient: 4.976649653975158
          powers: {beta: 5, elevator: 1}
        - coefficient: 6.93304732882856
          powers: {beta: 4, elevator: 1}
        - coefficient: 32.82143057578317
          powers: {alpha: 2, elevator: 1}
        - coefficient: -2.7308314007019114
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.337603750198322
          powers: {beta: 1, elevator: 1}
        - coefficient: 6125.813465648885
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -1.2150624640211458
          powers: {elevator: 1}
        - coefficient: 4.637788391495781
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.645278475087346
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.3530062565061602
          powers: {beta: 5, elevator: 1}
        - coefficient: -1123.0281436643725
          powers: {alpha: 3, beta: 3, elevator: 1}
        - coefficient: -7.5210336634614565
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 37.65922745044811
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -16.589546705549
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.46050132127742455
          powers: {beta: 3, elevator: 1}
        - coefficient: -68.99249666374278
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -1.2877092660858962
          powers: {elevator: 1}
        - coefficient: 121.38664570923686
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 54.34312893184742
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.9901838524476747
          powers: {beta: 4, elevator: 1}
        - coefficient: 0.8919592786420327
          powers: {alpha: 1, elevator: 1}
        - coefficient: -14.06896395566408
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -6.226464998427769
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2038.5787778250533
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 2438.173787048691
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -198.8947256786086
          powers: {alpha: 2, beta: 2, elevator: 1}
      - - coefficient: -0.9847150875532534
          powers: {elevator: 1}
        - coefficient: 2.501129436753306
          powers: {alpha: 1, elevator: 1}
        - coefficient: 199.46461299543483
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -28.978453759358626
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.7223095983403391
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.643107514411502
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.43870470254659855
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 2021.8395298746136
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 1.5061449592822267
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -6186.200328288246
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: -0.20861807756896747
          powers: {elevator: 1}
        - coefficient: 3.679692650318951
          powers: {alpha: 1, elevator: 1}
        - coefficient: -4.168974415865391
          powers: {beta: 2, elevator: 1}
        - coefficient: 5.977618289373427
          powers: {beta: 4, elevator: 1}
        - coefficient: -15.355815403945485
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 17.137006663359898
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 22.711153968338838
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.6979680075257333
          powers: {beta: 5, elevator: 1}
        - coefficient: -111.54320502109847
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.355239649845053
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: 3.0421169171749347
          powers: {alpha: 1, elevator: 1}
        - coefficient: -6.260427161001876
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.3487136944311547
          powers: {elevator: 1}
        - coefficient: 8.488201800310076
          powers: {beta: 4, elevator: 1}
        - coefficient: 96.28639911469922
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.1355022914432173
          powers: {beta: 5, elevator: 1}
        - coefficient: -12.140144223780053
          powers: {alpha: 2, elevator: 1}
        - coefficient: 88.91854895854009
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -22.929147394874335
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 0.36560694381998415
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: 0.6162167722769689
          powers: {elevator: 1}
        - coefficient: -3.7056512830653534
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.8452109019106342
          powers: {beta: 5, elevator: 1}
        - coefficient: 4.207389311818622
          powers: {beta: 4, elevator: 1}
        - coefficient: 3.3785858458332436
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 2.0057365809361873
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -5.533800374594026
          powers: {alpha: 2, elevator: 1}
        - coefficient: 97.63497811839328
          powers: {alpha: 3, elevator: 1}
        - coefficient: -2.089671940259668
          powers: {alpha: 1, elevator: 1}
        - coefficient: 675.3509957712121
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -65.1449528099195
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.49242459543697165
          powers: {elevator: 1}
        - coefficient: -12.140567386363752
          powers: {alpha: 2, elevator: 1}
        - coefficient: -51.55724586320489
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 419.7807058765803
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -384.87581984385747
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 1.8668107012292845
          powers: {beta: 5, elevator: 1}
        - coefficient: 25.469614578862828
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 0.45868104618646605
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.1731962924468544
          powers: {beta: 2, elevator: 1}
      - - coefficient: -15.055182036810487
          powers: {alpha: 1, elevator: 1}
        - coefficient: -1.3128355970643852
          powers: {elevator: 1}
        - coefficient: -14.744893203473321
          powers: {alpha: 2, elevator: 1}
        - coefficient: -170.8245531039402
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 1.4092569716824364
          powers: {beta: 5, elevator: 1}
        - coefficient: 2328.83012246118
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 11.667675917960784
          powers: {beta: 2, elevator: 1}
        - coefficient: -20.60138331370218
          powers: {beta: 4, elevator: 1}
        - coefficient: 99.96985128433194
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -903.0807116321305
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
      - - coefficient: -0.7023076236011645
          powers: {elevator: 1}
        - coefficient: 2.6733994154646563
          powers: {beta: 5, elevator: 1}
        - coefficient: 69.51966105350742
          powers: {alpha: 2, elevator: 1}
        - coefficient: -491.6150611481616
          powers: {alpha: 3, elevator: 1}
        - coefficient: 3.609730176837032
          powers: {beta: 2, elevator: 1}
        - coefficient: -53.68247202680563
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -31.137306756634754
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 51.65061084635126
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -7.256313225634545
          powers: {beta: 4, elevator: 1}
      - - coefficient: -0.3568162025090318
          powers: {elevator: 1}
        - coefficient: 2.638895966324932
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.621204568105308
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.262853640179524
          powers: {beta: 6, elevator: 1}
        - coefficient: 116.56795015135987
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -13.134643084424969
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -157.7185669378989
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 32.20917452497155
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -17.25483085517868
          powers: {alpha: 2, elevator: 1}
        - coefficient: -19.00164034464979
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.2279641147884256
          powers: {elevator: 1}
        - coefficient: 0.8721010165271879
          powers: {alpha: 1, elevator: 1}
        - coefficient: 7.038794361070049
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -10.551735592619533
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 0.1396797999473108
          powers: {beta: 1, elevator: 1}
        - coefficient: -124.96916069469839
          powers: {alpha: 3, elevator: 1}
        - coefficient: -24.76030378980328
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1.4789847292985572
          powers: {beta: 2, elevator: 1}
        - coefficient: -2.650937702348448
          powers: {beta: 4, elevator: 1}
        - coefficient: -830.490536135953
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -2.3568665775089443
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.537092694606353
          powers: {beta: 2, elevator: 1}
        - coefficient: 16.156620021051353
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.06743780807990964
          powers: {elevator: 1}
        - coefficient: -2.153171235237929
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.22911152399246587
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.8180630742058984
          powers: {beta: 5, elevator: 1}
        - coefficient: 0.6880930697759504
          powers: {alpha: 1, elevator: 1}
        - coefficient: 20.106716917940048
          powers: {alpha: 2, beta: 1, elevator: 1}
        - coefficient: -9.369200682713707
          powers: {alpha: 1, beta: 2, elevator: 1}
      - - coefficient: -0.17142553108599146
          powers: {elevator: 1}
        - coefficient: 0.46787599555028764
          powers: {beta: 2, elevator: 1}
        - coefficient: -1.1329553910170334
          powers: {alpha: 1, elevator: 1}
        - coefficient: -34.83351946492088
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -0.41141557030028963
          powers: {beta: 3, elevator: 1}
        - coefficient: 0.8504775739808261
          powers: {beta: 4, elevator: 1}
        - coefficient: 318.1004300354551
          powers: {alpha: 3, elevator: 1}
        - coefficient: 70.83734282131503
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 0.19422125731476964
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -3.3293673264901336
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.48787722821848317
          powers: {elevator: 1}
        - coefficient: 2.7357404601578557
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.7747829226132
          powers: {alpha: 1, elevator: 1}
        - coefficient: 13.590242604347914
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -19.566110039169818
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -2.029906989739362
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.2962489594363039
          powers: {beta: 3, elevator: 1}
        - coefficient: -19.371236904987196
          powers: {alpha: 2, elevator: 1}
        - coefficient: -83.34115350729371
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.6798077775111834
          powers: {elevator: 1}
        - coefficient: 4.867489705133473
          powers: {beta: 2, elevator: 1}
        - coefficient: -4.791265448439221
          powers: {beta: 4, elevator: 1}
        - coefficient: 8.863734932206908
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.2820140205417294
          powers: {alpha: 1, elevator: 1}
        - coefficient: -21.35557260139566
          powers: {alpha: 3, elevator: 1}
        - coefficient: -694.7709158268075
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 0.09753023664452233
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.07189137384785989
          powers: {beta: 3, elevator: 1}
        - coefficient: 12.736523982662991
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -0.7155168985371066
          powers: {elevator: 1}
        - coefficient: 5.562309028927084
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.4411784447914866
          powers: {alpha: 1, elevator: 1}
        - coefficient: -0.6261090390289142
          powers: {alpha: 2, elevator: 1}
        - coefficient: -5.5103672520400915
          powers: {beta: 4, elevator: 1}
        - coefficient: -5.065598007729259
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 1214.7153524303048
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -87.06065257537108
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 199.5372166733298
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -55.709962970470606
          powers: {alpha: 3, elevator: 1}
      - - coefficient: 3.5985523415607
          powers: {alpha: 1, elevator: 1}
        - coefficient: 22.936419532544658
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.6277730542854085
          powers: {beta: 2, elevator: 1}
        - coefficient: -15.553101855254955
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 48.91991096452758
          powers: {alpha: 3, elevator: 1}
        - coefficient: 26.21582404116675
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -0.1694816831097445
          powers: {elevator: 1}
        - coefficient: -29.738664890616256
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -200.18513341276568
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 593.1221776461484
          powers: {alpha: 3, beta: 4, elevator: 1}
      - - coefficient: 2.995065904253015
          powers: {elevator: 1}
        - coefficient: 16.832631938217887
          powers: {alpha: 1, elevator: 1}
        - coefficient: 6.878906814850267
          powers: {alpha: 2, elevator: 1}
        - coefficient: 119.63214067219614
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -6.36838691505403
          powers: {beta: 2, elevator: 1}
        - coefficient: -262.9369395470895
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -80.63219690796028
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 10.566756948189322
          powers: {beta: 4, elevator: 1}
        - coefficient: -155.59439457595937
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 129.66995746269555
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
      - - coefficient: -19468.479812501897
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: -1.7829630523889977
          powers: {beta: 5, elevator: 1}
        - coefficient: -560.7197078868251
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 1090.506218632848
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1.8596889062893283
          powers: {beta: 4, elevator: 1}
        - coefficient: 10256.659020819601
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: -0.8459278426121504
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -0.059876007679861655
          powers: {elevator: 1}
      - - coefficient: -2.553691946298604
          powers: {alpha: 1, beta: 1, elevator: 1}
        - coefficient: -1.0753314871913504
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.03648606109833801
          powers: {elevator: 1}
        - coefficient: 9.719106533378062
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -2.1924409722174643
          powers: {beta: 2, elevator: 1}
        - coefficient: -20.140861796350578
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 15.164464732903193
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 63.5804780316191
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 5.883926604151806
          powers: {beta: 4, elevator: 1}
        - coefficient: -58.50359814008554
          powers: {alpha: 2, beta: 6, elevator: 1}
      - - coefficient: -39.53148946388242
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -0.03235531221147925
          powers: {elevator: 1}
        - coefficient: 17.307064641005937
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -0.046140900588780384
          powers: {beta: 5, elevator: 1}
        - coefficient: -2.485351667113228
          powers: {beta: 2, elevator: 1}
        - coefficient: -0.12560945247775926
          powers: {beta: 1, elevator: 1}
        - coefficient: 5.206717133908176
          powers: {beta: 4, elevator: 1}
        - coefficient: -1571.9350182924088
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: 0.8420642787748696
          powers: {alpha: 1, elevator: 1}
        - coefficient: 588.7946152791184
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -1.268832990482593
          powers: {beta: 2, elevator: 1}
        - coefficient: 95.74555521154576
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: 1.4808874861000267
          powers: {beta: 4, elevator: 1}
        - coefficient: 17.208958806414316
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 6.149923858800975
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: -0.05467644134761326
          powers: {elevator: 1}
        - coefficient: 0.8874608673334659
          powers: {beta: 5, elevator: 1}
        - coefficient: -72.10937628093231
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -24.582138047836686
          powers: {alpha: 2, elevator: 1}
        - coefficient: -34.376571979061296
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.003315475259938494
          powers: {elevator: 1}
        - coefficient: -3.327226926687077
          powers: {beta: 6, elevator: 1}
        - coefficient: -34.81908407543461
          powers: {alpha: 2, elevator: 1}
        - coefficient: 0.41385281704790516
          powers: {beta: 3, elevator: 1}
        - coefficient: -0.9857000616865551
          powers: {alpha: 1, elevator: 1}
        - coefficient: -8.092320971669464
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 398.5479974127878
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 5.2328305774319155
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: 18.238364494225646
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -32.50193631231841
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: -0.30093167179406477
          powers: {elevator: 1}
        - coefficient: -0.6979091329629497
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.8249326280630198
          powers: {alpha: 2, elevator: 1}
        - coefficient: 2.4821377638477045
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.8726459355568768
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -7.458804474446106
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -2.816396786143929
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -5.680520121629535
          powers: {beta: 4, elevator: 1}
        - coefficient: -99.54798662976648
          powers: {alpha: 3, elevator: 1}
        - coefficient: 914.2152940830146
          powers: {alpha: 3, beta: 6, elevator: 1}
      - - coefficient: -0.536730703647926
          powers: {elevator: 1}
        - coefficient: -1.793933552608522
          powers: {alpha: 1, elevator: 1}
        - coefficient: -81.14787639916798
          powers: {alpha: 3, elevator: 1}
        - coefficient: -0.948570970571702
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.27520518954423406
          powers: {alpha: 2, elevator: 1}
        - coefficient: 2.956529727244851
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.4281550411336106
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 4.454195528904216
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -5.83453337635041
          powers: {beta: 4, elevator: 1}
        - coefficient: 148.78742804750908
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -0.6065523956742728
          powers: {elevator: 1}
        - coefficient: -1.446932583195073
          powers: {beta: 5, elevator: 1}
        - coefficient: 1.9355032147781204
          powers: {alpha: 1, elevator: 1}
        - coefficient: 12.518595234894375
          powers: {alpha: 2, elevator: 1}
        - coefficient: -3.3296988211623524
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: -1.9517831911268835
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: -74.572922694121
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: -47.11576495661007
          powers: {alpha: 3, elevator: 1}
        - coefficient: -5.541358436833321
          powers: {beta: 4, elevator: 1}
        - coefficient: 2.8865081975846203
          powers: {beta: 2, elevator: 1}
      - - coefficient: 4.439207254459035
          powers: {beta: 2, elevator: 1}
        - coefficient: -18.123225683194608
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 34.5986050377971
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.3919784484062545
          powers: {alpha: 1, elevator: 1}
        - coefficient: 19.35980917797578
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -1.5595823291606254
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.3703066473572672
          powers: {elevator: 1}
        - coefficient: -183.5949528733486
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -10.049898966133316
          powers: {beta: 4, elevator: 1}
        - coefficient: 311.6624381058482
          powers: {alpha: 2, beta: 4, elevator: 1}
      - - coefficient: -12.129048458995868
          powers: {beta: 2, elevator: 1}
        - coefficient: -49.1363337363887
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -5.983724730042496
          powers: {alpha: 2, elevator: 1}
        - coefficient: -97.0730188620446
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 3.923186250863963
          powers: {beta: 6, elevator: 1}
        - coefficient: -1.453622786393268
          powers: {beta: 5, elevator: 1}
        - coefficient: 131.43141623812187
          powers: {alpha: 1, beta: 6, elevator: 1}
        - coefficient: 2411.1253279220623
          powers: {alpha: 3, beta: 4, elevator: 1}
        - coefficient: 11.028863014968831
          powers: {beta: 4, elevator: 1}
        - coefficient: -5216.184785212108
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
      - - coefficient: -1.7648259557349188
          powers: {elevator: 1}
        - coefficient: 0.6881655706858107
          powers: {beta: 2, elevator: 1}
        - coefficient: 138.50146451034817
          powers: {alpha: 3, elevator: 1}
        - coefficient: -55.784484144591616
          powers: {alpha: 2, beta: 5, elevator: 1}
        - coefficient: -30.579163309331857
          powers: {alpha: 2, beta: 6, elevator: 1}
        - coefficient: 21.842595307161165
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: 2.5980964231423376
          powers: {beta: 6, elevator: 1}
      - - coefficient: -1.731520696094344
          powers: {elevator: 1}
        - coefficient: 2.3275701583500594
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.1110580456334949
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.43597725382874414
          powers: {beta: 3, elevator: 1}
        - coefficient: -1.7808692705045377
          powers: {beta: 4, elevator: 1}
        - coefficient: -23.76111015746772
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 11.816059596240354
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -28.076812658139584
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -169.5113128777084
          powers: {alpha: 3, elevator: 1}
        - coefficient: -19.386797308818434
          powers: {alpha: 2, elevator: 1}
      - - coefficient: -1.617281130775302
          powers: {elevator: 1}
        - coefficient: 2.8304877012264202
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.07143343528566597
          powers: {beta: 1, elevator: 1}
        - coefficient: -2.6877825060766267
          powers: {beta: 4, elevator: 1}
        - coefficient: -8.566574172233688
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 5.187926527831031
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 30.65428870569852
          powers: {alpha: 2, elevator: 1}
        - coefficient: -83.52513452588845
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1121.8060698581592
          powers: {alpha: 3, beta: 2, elevator: 1}
      - - coefficient: -1.394844736245458
          powers: {elevator: 1}
        - coefficient: 3.0055996954746558
          powers: {beta: 2, elevator: 1}
        - coefficient: 3.788736276591337
          powers: {alpha: 1, elevator: 1}
        - coefficient: -2.2631795907977468
          powers: {beta: 4, elevator: 1}
        - coefficient: -493.8339000092288
          powers: {alpha: 3, elevator: 1}
        - coefficient: -5807.436448233705
          powers: {alpha: 3, beta: 6, elevator: 1}
        - coefficient: -152.04881230355386
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -3.239658792659891
          powers: {alpha: 1, beta: 3, elevator: 1}
        - coefficient: 25.648810205781437
          powers: {alpha: 2, beta: 3, elevator: 1}
        - coefficient: -0.43567476365330765
          powers: {beta: 5, elevator: 1}
      - - coefficient: -1.0966802708408414
          powers: {elevator: 1}
        - coefficient: 1.750638251677171
          powers: {beta: 2, elevator: 1}
        - coefficient: 2.717284824305538
          powers: {alpha: 1, elevator: 1}
        - coefficient: -12.526285110220796
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: 11.511000161613225
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: 5.926555064239739
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 38.474797313846715
          powers: {alpha: 2, elevator: 1}
        - coefficient: -0.033215232128924604
          powers: {beta: 4, elevator: 1}
        - coefficient: -0.0750743252195591
          powers: {beta: 3, elevator: 1}
        - coefficient: -234.52900614872095
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.7264616629619561
          powers: {elevator: 1}
        - coefficient: 0.5527486864169626
          powers: {beta: 2, elevator: 1}
        - coefficient: 0.8057322919960606
          powers: {alpha: 1, elevator: 1}
        - coefficient: 117.97104542985912
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 0.4829497392493633
          powers: {beta: 5, elevator: 1}
        - coefficient: 3.8096211933665356
          powers: {alpha: 1, beta: 5, elevator: 1}
        - coefficient: 1.4034266744879367
          powers: {beta: 4, elevator: 1}
        - coefficient: -1.5923341527595736
          powers: {alpha: 2, elevator: 1}
        - coefficient: 88.37546694237867
          powers: {alpha: 3, elevator: 1}
      - - coefficient: -0.44716446724682907
          powers: {elevator: 1}
        - coefficient: 1.6282014836757353
          powers: {beta: 4, elevator: 1}
        - coefficient: 1.3002803147330484
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.0021258893235183
          powers: {beta: 5, elevator: 1}
        - coefficient: -6.911543773014145
          powers: {alpha: 1, beta: 4, elevator: 1}
        - coefficient: -8.886293174741608
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.2486054037847978
          powers: {alpha: 1, beta: 5, elevator: 1}
      - - coefficient: -0.34640934971391724
          powers: {elevator: 1}
        - coefficient: 0.4889087310125123
          powers: {beta: 2, elevator: 1}
        - coefficient: 1.377445094824505
          powers: {beta: 5, elevator: 1}
        - coefficient: -0.0024455376444821367
          powers: {alpha: 1, elevator: 1}
        - coefficient: 1.785707923906666
          powers: {alpha: 2, elevator: 1}
        - coefficient: 14.484695443947574
          powers: {alpha: 2, beta: 2, elevator: 1}
        - coefficient: -4.775733787426548
          powers: {alpha: 1, beta: 6, elevator: 1}
      - - coefficient: -0.3585326525360358
          powers: {elevator: 1}
        - coefficient: 0.14689039681857755
          powers: {alpha: 3, elevator: 1}
        - coefficient: 1.5751858378880035
          powers: {beta: 5, elevator: 1}
        - coefficient: 5.333490210724323
          powers: {alpha: 2, elevator: 1}
        - coefficient: 1.083247617695611
          powers: {beta: 2, elevator: 1}
        - coefficient: -79.24597875920684
          powers: {alpha: 2, beta: 4, elevator: 1}
        - coefficient: -22.349636866002644
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 14.612014894221275
          powers: {alpha: 1, beta: 2, elevator: 1}
        - coefficient: -0.7887677578382783
          powers: {beta: 4, elevator: 1}
        - coefficient: -27.061322245928107
          powers: {alpha: 1, beta: 4, elevator: 1}
      - - coefficient: 6.342280959205393
          powers: {alpha: 1, elevator: 1}
        - coefficient: 0.7817116636170408
          powers: {beta: 3, elevator: 1}
        - coefficient: 1.5710133796302221
          powers: {beta: 2, elevator: 1}
        - coefficient: -3.9225802436488273
          powers: {beta: 4, elevator: 1}
        - coefficient: 73.43877741010576
          powers: {alpha: 3, elevator: 1}
        - coefficient: 0.3289411458598928
          powers: {elevator: 1}
        - coefficient: -0.0026926251283455284
          powers: {beta: 1, elevator: 1}
        - coefficient: -61.77836492415594
          powers: {alpha: 3, beta: 2, elevator: 1}
        - coefficient: 23.996031488373365
          powers: {alpha: 2, elevator: 1}
        - coefficient: -20.1126790585244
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
      - - coefficient: 31.973113914894018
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
      - - coefficient: -2.769368434140819
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -95.94811737186589
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 200.30176555043099
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -317.71990102582566
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -1.8485935570248282
          powers: {beta: 1, aileron: 1}
        - coefficient: -47.893267386226164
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
      - - coefficient: 0.2335964249528986
          powers: {alpha: 1, aileron: 1}
        - coefficient: -0.3259693642314825
          powers: {aileron: 1}
        - coefficient: 8.428183824656962
          powers: {beta: 4, aileron: 1}
        - coefficient: -1440.4506538780977
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -46.088164307096015
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 3.449150461266648
          powers: {beta: 2, aileron: 1}
        - coefficient: 712.8132710723412
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -70.19073221613867
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 120.2289567310309
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -0.2799639505584504
          powers: {aileron: 1}
        - coefficient: 4.018995211936432
          powers: {beta: 4, aileron: 1}
        - coefficient: 156.1742681951312
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 3807.0851181295848
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -1.086823369771784
          powers: {beta: 2, aileron: 1}
        - coefficient: -775.9763438265993
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -87.43628671922748
          powers: {alpha: 3, aileron: 1}
        - coefficient: -12.31868374149795
          powers: {alpha: 2, aileron: 1}
      - - coefficient: -0.1501590203495573
          powers: {aileron: 1}
        - coefficient: -6350.112755141816
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -2.023083513986891
          powers: {beta: 2, aileron: 1}
        - coefficient: 3.048717573419535
          powers: {beta: 4, aileron: 1}
        - coefficient: 2.2844253958844205
          powers: {alpha: 1, aileron: 1}
        - coefficient: -9.244407358286717
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 72.89221799873516
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 2.6244959252084787
          powers: {alpha: 2, aileron: 1}
        - coefficient: -309.0519118771393
          powers: {alpha: 3, aileron: 1}
        - coefficient: -21.99431399857837
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.1750668755632457
          powers: {aileron: 1}
        - coefficient: 17.7781335768973
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 4.10613632583918
          powers: {beta: 4, aileron: 1}
        - coefficient: -1.9895226489509712
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.255136110952991
          powers: {alpha: 1, aileron: 1}
        - coefficient: 275.94819972372125
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1860.7517083359328
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 3.915165737579639
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 14.327092415387746
          powers: {alpha: 2, aileron: 1}
        - coefficient: -39.162660452623555
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -0.2668362893936215
          powers: {aileron: 1}
        - coefficient: -138.94219822046162
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.7184721996492913
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.8728569002022671
          powers: {beta: 4, aileron: 1}
        - coefficient: -86.20157545652741
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -12.704739610056922
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: 1.6685631248235435
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -39.449881678496105
          powers: {alpha: 2, aileron: 1}
        - coefficient: 36.40483232303381
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: -0.30550278089131366
          powers: {aileron: 1}
        - coefficient: -623.254185057692
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.9240398795984003
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 6.164582239928248
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -1.2283125332728728
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1.3738617143471643
          powers: {beta: 2, aileron: 1}
        - coefficient: 1533.9239479536166
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -3409.076438235851
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 4.502665931480667
          powers: {beta: 4, aileron: 1}
        - coefficient: -3.70895672512105
          powers: {beta: 6, aileron: 1}
      - - coefficient: -0.4448487306324349
          powers: {aileron: 1}
        - coefficient: -8.020907664164852
          powers: {alpha: 1, aileron: 1}
        - coefficient: 151.1649117383507
          powers: {alpha: 3, aileron: 1}
        - coefficient: 22.253361178669397
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.6899063878571923
          powers: {beta: 2, aileron: 1}
        - coefficient: -2.948526601269976
          powers: {beta: 4, aileron: 1}
        - coefficient: 5610.5856085804635
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 68.3127207574296
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -113.95781662672809
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -3862.9252153177886
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -0.9079811303263547
          powers: {aileron: 1}
        - coefficient: -331.9895387374787
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 195.35226530206145
          powers: {alpha: 3, aileron: 1}
        - coefficient: 223.99482625930628
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -12.374080653738718
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -11.00428382929803
          powers: {beta: 6, aileron: 1}
        - coefficient: 2.81954117788687
          powers: {beta: 2, aileron: 1}
        - coefficient: 195.74405271939415
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -4.176684384604042
          powers: {alpha: 2, aileron: 1}
        - coefficient: 12.268883070754352
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 94.79100736854278
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 23.494340500972932
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.8914021576244541
          powers: {aileron: 1}
        - coefficient: 144.42094998884915
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -131.42798328241636
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 351.70603083483144
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -8.41162693558285
          powers: {beta: 2, aileron: 1}
      - - coefficient: -1225.5563107843325
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -3.7561475321181077
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1621.1114737850583
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -1.2156017124025307
          powers: {aileron: 1}
        - coefficient: 95.80101417903758
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 15.774051196258993
          powers: {beta: 2, aileron: 1}
        - coefficient: -354.70709145931403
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
      - - coefficient: -0.2335964249528986
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.3259693642314825
          powers: {aileron: 1}
        - coefficient: -8.428183824656962
          powers: {beta: 4, aileron: 1}
        - coefficient: 1440.4506538780977
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 46.088164307096015
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.449150461266648
          powers: {beta: 2, aileron: 1}
        - coefficient: -712.8132710723412
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 70.19073221613867
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -120.2289567310309
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 0.2799639505584504
          powers: {aileron: 1}
        - coefficient: -4.018995211936432
          powers: {beta: 4, aileron: 1}
        - coefficient: -156.1742681951312
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -3807.0851181295848
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 1.086823369771784
          powers: {beta: 2, aileron: 1}
        - coefficient: 775.9763438265993
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 87.43628671922748
          powers: {alpha: 3, aileron: 1}
        - coefficient: 12.31868374149795
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.1501590203495573
          powers: {aileron: 1}
        - coefficient: 6350.112755141816
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 2.023083513986891
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.048717573419535
          powers: {beta: 4, aileron: 1}
        - coefficient: -2.2844253958844205
          powers: {alpha: 1, aileron: 1}
        - coefficient: 9.244407358286717
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -72.89221799873516
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -2.6244959252084787
          powers: {alpha: 2, aileron: 1}
        - coefficient: 309.0519118771393
          powers: {alpha: 3, aileron: 1}
        - coefficient: 21.99431399857837
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.1750668755632457
          powers: {aileron: 1}
        - coefficient: -17.7781335768973
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -4.10613632583918
          powers: {beta: 4, aileron: 1}
        - coefficient: 1.9895226489509712
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.255136110952991
          powers: {alpha: 1, aileron: 1}
        - coefficient: -275.94819972372125
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1860.7517083359328
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -3.915165737579639
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -14.327092415387746
          powers: {alpha: 2, aileron: 1}
        - coefficient: 39.162660452623555
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: 0.2668362893936215
          powers: {aileron: 1}
        - coefficient: 138.94219822046162
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.7184721996492913
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.8728569002022671
          powers: {beta: 4, aileron: 1}
        - coefficient: 86.20157545652741
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 12.704739610056922
          powers: {alpha: 1, beta: 6, aileron: 1}
        - coefficient: -1.6685631248235435
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 39.449881678496105
          powers: {alpha: 2, aileron: 1}
        - coefficient: -36.40483232303381
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.30550278089131366
          powers: {aileron: 1}
        - coefficient: 623.254185057692
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.9240398795984003
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -6.164582239928248
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 1.2283125332728728
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1.3738617143471643
          powers: {beta: 2, aileron: 1}
        - coefficient: -1533.9239479536166
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 3409.076438235851
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -4.502665931480667
          powers: {beta: 4, aileron: 1}
        - coefficient: 3.70895672512105
          powers: {beta: 6, aileron: 1}
      - - coefficient: 0.4448487306324349
          powers: {aileron: 1}
        - coefficient: 8.020907664164852
          powers: {alpha: 1, aileron: 1}
        - coefficient: -151.1649117383507
          powers: {alpha: 3, aileron: 1}
        - coefficient: -22.253361178669397
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.6899063878571923
          powers: {beta: 2, aileron: 1}
        - coefficient: 2.948526601269976
          powers: {beta: 4, aileron: 1}
        - coefficient: -5610.5856085804635
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -68.3127207574296
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 113.95781662672809
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 3862.9252153177886
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 0.9079811303263547
          powers: {aileron: 1}
        - coefficient: 331.9895387374787
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -195.35226530206145
          powers: {alpha: 3, aileron: 1}
        - coefficient: -223.99482625930628
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 12.374080653738718
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 11.00428382929803
          powers: {beta: 6, aileron: 1}
        - coefficient: -2.81954117788687
          powers: {beta: 2, aileron: 1}
        - coefficient: -195.74405271939415
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 4.176684384604042
          powers: {alpha: 2, aileron: 1}
        - coefficient: -12.268883070754352
          powers: {alpha: 1, beta: 4, aileron: 1}
      - - coefficient: -94.79100736854278
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -23.494340500972932
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.8914021576244541
          powers: {aileron: 1}
        - coefficient: -144.42094998884915
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 131.42798328241636
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -351.70603083483144
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 8.41162693558285
          powers: {beta: 2, aileron: 1}
      - - coefficient: 1225.5563107843325
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 3.7561475321181077
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1621.1114737850583
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 1.2156017124025307
          powers: {aileron: 1}
        - coefficient: -95.80101417903758
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -15.774051196258993
          powers: {beta: 2, aileron: 1}
        - coefficient: 354.70709145931403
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
      - - coefficient: 0.061272138946076214
          powers: {beta: 1, aileron: 1}
      - - coefficient: -0.5730517421531246
          powers: {alpha: 1, beta: 1, aileron: 1}
      - - coefficient: -0.5181490484990268
          powers: {alpha: 1, beta: 1, aileron: 1}
      - []
      - []
      - []
      - - coefficient: 2.4975667326858257
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 21.807116690418944
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 38.05184069930721
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 1.4544818595089954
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
      - - coefficient: 367.59757217394434
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -2.989768823602238
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.2771697002512512
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.11680883628785964
          powers: {aileron: 1}
        - coefficient: 49.91245314065645
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -8.130089590680242
          powers: {alpha: 3, aileron: 1}
      - - coefficient: 14.727713694824988
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.07874892489430908
          powers: {aileron: 1}
        - coefficient: 254.2589169979656
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.889104711208086
          powers: {beta: 4, aileron: 1}
        - coefficient: -0.4925001645692337
          powers: {alpha: 1, aileron: 1}
        - coefficient: -15.423621514049891
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: -0.6987435002475967
          powers: {beta: 2, aileron: 1}
        - coefficient: -944.4638879029875
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.7488037871054052
          powers: {beta: 2, aileron: 1}
        - coefficient: -61.64351111710819
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -3069.7382693393774
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 99.88274714897224
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.1119429889157624
          powers: {alpha: 1, aileron: 1}
        - coefficient: -172.18866942165624
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 8.553241447705508
          powers: {alpha: 2, aileron: 1}
        - coefficient: 446.7551677829408
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: 16.294144577110806
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.05582597587546869
          powers: {aileron: 1}
        - coefficient: 0.5412465282679131
          powers: {beta: 2, aileron: 1}
        - coefficient: 1.4601427357841927
          powers: {alpha: 1, aileron: 1}
        - coefficient: -1169.0022739356805
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -21.159220832505042
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1.204789087066556
          powers: {beta: 4, aileron: 1}
        - coefficient: 300.493178054162
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: 0.28536612741975925
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.10354924073863096
          powers: {aileron: 1}
        - coefficient: -11.666958887669894
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.8062316805870846
          powers: {alpha: 1, aileron: 1}
        - coefficient: 5.177554714033972
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -44.45208267664651
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.04348486850901005
          powers: {beta: 4, aileron: 1}
        - coefficient: 520.1063563035163
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: 1.769913348924804
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.8728680429526761
          powers: {alpha: 1, aileron: 1}
        - coefficient: 3.5143946014627154
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.059973255247986065
          powers: {aileron: 1}
        - coefficient: 142.62321040831264
          powers: {alpha: 3, aileron: 1}
        - coefficient: -160.54977314747606
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 201.8348149435026
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -3.9321402128324867
          powers: {beta: 4, aileron: 1}
        - coefficient: 25.23719754305618
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1.74883059576931
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 1.804577053880619
          powers: {beta: 6, aileron: 1}
        - coefficient: -0.12546391245025812
          powers: {aileron: 1}
        - coefficient: -10.692964404616081
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.36502640674362674
          powers: {beta: 2, aileron: 1}
        - coefficient: 814.6000942212811
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 54.79033605587283
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -33.88621498636396
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 3.3021902626692974
          powers: {alpha: 1, aileron: 1}
        - coefficient: -67.99316616433872
          powers: {alpha: 3, aileron: 1}
        - coefficient: -1261.56886932382
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: -685.1217993364444
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -0.6514219281708633
          powers: {alpha: 1, aileron: 1}
        - coefficient: -440.55253093408044
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 68.92636497205285
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.0019046964687252858
          powers: {aileron: 1}
        - coefficient: 169.2199538700157
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 2.9136481308127444
          powers: {beta: 6, aileron: 1}
        - coefficient: 5.267512931369611
          powers: {alpha: 2, aileron: 1}
        - coefficient: -47.353909735412564
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 24.861723235688395
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -100.6098458938936
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -28.65403450423663
          powers: {beta: 4, aileron: 1}
        - coefficient: -683.8679039670227
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: 14.788280171006617
          powers: {alpha: 2, aileron: 1}
        - coefficient: 1634.3550611098162
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: 1262.1295070051146
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 10.836026348301871
          powers: {beta: 2, aileron: 1}
        - coefficient: 3.0152286844062064
          powers: {alpha: 1, aileron: 1}
      - - coefficient: 897.2187372818429
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 335.6385004267155
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -179.9506466839636
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 0.5755842999124041
          powers: {aileron: 1}
        - coefficient: -16.222324554112596
          powers: {beta: 2, aileron: 1}
        - coefficient: 5.740080305005153
          powers: {alpha: 1, aileron: 1}
        - coefficient: 313.5632414706858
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
      - - coefficient: -367.59757217394434
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 2.989768823602238
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.2771697002512512
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.11680883628785964
          powers: {aileron: 1}
        - coefficient: -49.91245314065645
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 8.130089590680242
          powers: {alpha: 3, aileron: 1}
      - - coefficient: -14.727713694824988
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.07874892489430908
          powers: {aileron: 1}
        - coefficient: -254.2589169979656
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.889104711208086
          powers: {beta: 4, aileron: 1}
        - coefficient: 0.4925001645692337
          powers: {alpha: 1, aileron: 1}
        - coefficient: 15.423621514049891
          powers: {alpha: 3, beta: 4, aileron: 1}
        - coefficient: 0.6987435002475967
          powers: {beta: 2, aileron: 1}
        - coefficient: 944.4638879029875
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.7488037871054052
          powers: {beta: 2, aileron: 1}
        - coefficient: 61.64351111710819
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 3069.7382693393774
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -99.88274714897224
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.1119429889157624
          powers: {alpha: 1, aileron: 1}
        - coefficient: 172.18866942165624
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -8.553241447705508
          powers: {alpha: 2, aileron: 1}
        - coefficient: -446.7551677829408
          powers: {alpha: 2, beta: 6, aileron: 1}
        - coefficient: -16.294144577110806
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -0.05582597587546869
          powers: {aileron: 1}
        - coefficient: -0.5412465282679131
          powers: {beta: 2, aileron: 1}
        - coefficient: -1.4601427357841927
          powers: {alpha: 1, aileron: 1}
        - coefficient: 1169.0022739356805
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 21.159220832505042
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1.204789087066556
          powers: {beta: 4, aileron: 1}
        - coefficient: -300.493178054162
          powers: {alpha: 2, beta: 4, aileron: 1}
      - - coefficient: -0.28536612741975925
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.10354924073863096
          powers: {aileron: 1}
        - coefficient: 11.666958887669894
          powers: {alpha: 2, aileron: 1}
        - coefficient: 0.8062316805870846
          powers: {alpha: 1, aileron: 1}
        - coefficient: -5.177554714033972
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: 44.45208267664651
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.04348486850901005
          powers: {beta: 4, aileron: 1}
        - coefficient: -520.1063563035163
          powers: {alpha: 3, beta: 2, aileron: 1}
      - - coefficient: -1.769913348924804
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.8728680429526761
          powers: {alpha: 1, aileron: 1}
        - coefficient: -3.5143946014627154
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.059973255247986065
          powers: {aileron: 1}
        - coefficient: -142.62321040831264
          powers: {alpha: 3, aileron: 1}
        - coefficient: 160.54977314747606
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -201.8348149435026
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 3.9321402128324867
          powers: {beta: 4, aileron: 1}
        - coefficient: -25.23719754305618
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1.74883059576931
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: -1.804577053880619
          powers: {beta: 6, aileron: 1}
        - coefficient: 0.12546391245025812
          powers: {aileron: 1}
        - coefficient: 10.692964404616081
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.36502640674362674
          powers: {beta: 2, aileron: 1}
        - coefficient: -814.6000942212811
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -54.79033605587283
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 33.88621498636396
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -3.3021902626692974
          powers: {alpha: 1, aileron: 1}
        - coefficient: 67.99316616433872
          powers: {alpha: 3, aileron: 1}
        - coefficient: 1261.56886932382
          powers: {alpha: 3, beta: 4, aileron: 1}
      - - coefficient: 685.1217993364444
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: 0.6514219281708633
          powers: {alpha: 1, aileron: 1}
        - coefficient: 440.55253093408044
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -68.92636497205285
          powers: {alpha: 3, aileron: 1}
        - coefficient: -0.0019046964687252858
          powers: {aileron: 1}
        - coefficient: -169.2199538700157
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -2.9136481308127444
          powers: {beta: 6, aileron: 1}
        - coefficient: -5.267512931369611
          powers: {alpha: 2, aileron: 1}
        - coefficient: 47.353909735412564
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -24.861723235688395
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 100.6098458938936
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: 28.65403450423663
          powers: {beta: 4, aileron: 1}
        - coefficient: 683.8679039670227
          powers: {alpha: 2, beta: 2, aileron: 1}
        - coefficient: -14.788280171006617
          powers: {alpha: 2, aileron: 1}
        - coefficient: -1634.3550611098162
          powers: {alpha: 3, beta: 6, aileron: 1}
        - coefficient: -1262.1295070051146
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: -10.836026348301871
          powers: {beta: 2, aileron: 1}
        - coefficient: -3.0152286844062064
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -897.2187372818429
          powers: {alpha: 3, beta: 2, aileron: 1}
        - coefficient: -335.6385004267155
          powers: {alpha: 2, beta: 4, aileron: 1}
        - coefficient: 179.9506466839636
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.5755842999124041
          powers: {aileron: 1}
        - coefficient: 16.222324554112596
          powers: {beta: 2, aileron: 1}
        - coefficient: -5.740080305005153
          powers: {alpha: 1, aileron: 1}
        - coefficient: -313.5632414706858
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
      - coefficient: 16.542409469963236
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 0.3457626081404589
        powers: {beta: 5, rudder: 1}
      - coefficient: -114.36646517240807
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: -26.438424123587446
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -4.082281559581291
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 255.2127321305873
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 22.701961591098563
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 8.422285974596901
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: -245.31115706981134
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -2.779383663821881
        powers: {alpha: 1, beta: 3, rudder: 1}
      - coefficient: 101.46751010164982
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -13.624267294724882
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
      - coefficient: -113.6558427947336
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: -0.14293393684176325
        powers: {rudder: 1}
      - coefficient: 25.728110988251995
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 2.7310077328520648
        powers: {beta: 6, rudder: 1}
      - coefficient: -91.08429388333181
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 67.93980010709109
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: -4.9496120099668905
        powers: {alpha: 1, beta: 4, rudder: 1}
      - coefficient: 40.719419149231896
        powers: {alpha: 7, rudder: 1}
      - coefficient: -178.21880155452763
        powers: {alpha: 6, rudder: 1}
      - coefficient: 293.2908148926625
        powers: {alpha: 5, rudder: 1}
      - coefficient: -221.81290950175168
        powers: {alpha: 4, rudder: 1}
      - coefficient: 74.11883712593482
        powers: {alpha: 3, rudder: 1}
      - coefficient: 404.79789180033043
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -189.8002957063026
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -677.4529358788276
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 530.4826569909013
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -8.308163167209374
        powers: {alpha: 2, rudder: 1}
      - coefficient: 44.18568976839914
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
      - coefficient: 113.6558427947336
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.14293393684176325
        powers: {rudder: 1}
      - coefficient: -25.728110988251995
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -2.7310077328520648
        powers: {beta: 6, rudder: 1}
      - coefficient: 91.08429388333181
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: -67.93980010709109
        powers: {alpha: 5, beta: 4, rudder: 1}
      - coefficient: 4.9496120099668905
        powers: {alpha: 1, beta: 4, rudder: 1}
      - coefficient: -40.719419149231896
        powers: {alpha: 7, rudder: 1}
      - coefficient: 178.21880155452763
        powers: {alpha: 6, rudder: 1}
      - coefficient: -293.2908148926625
        powers: {alpha: 5, rudder: 1}
      - coefficient: 221.81290950175168
        powers: {alpha: 4, rudder: 1}
      - coefficient: -74.11883712593482
        powers: {alpha: 3, rudder: 1}
      - coefficient: -404.79789180033043
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: 189.8002957063026
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: 677.4529358788276
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -530.4826569909013
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 8.308163167209374
        powers: {alpha: 2, rudder: 1}
      - coefficient: -44.18568976839914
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
        rudder: [-0.5235987755982988, 0.5235987755982988]
      scale: 1.0
      hold: rational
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
        rudder: [0.02493327502849042, 0.5235987755982988]
      scale: 1.0
      hold: rational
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
      - - coefficient: -47.85149847093315
          powers: {q_hat: 1}
        - coefficient: 31.66136263234245
          powers: {alpha: 1, q_hat: 1}
      - - coefficient: -41.65810296462844
          powers: {q_hat: 1}
        - coefficient: 40.86741365157895
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 9345.765833400663
          powers: {alpha: 1, q_hat: 3}
        - coefficient: -783494.1727805173
          powers: {q_hat: 4}
        - coefficient: -14655198.319514038
          powers: {alpha: 1, q_hat: 4}
        - coefficient: -2192.1470301835984
          powers: {q_hat: 3}
      - - coefficient: -29.057753233636088
          powers: {q_hat: 1}
        - coefficient: 4870.444317045175
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -178297.0624019975
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -2249.9966366969497
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -175353.26082785026
          powers: {q_hat: 3}
        - coefficient: -652615226.2111614
          powers: {alpha: 3, q_hat: 3}
      - - coefficient: -43.023885428004625
          powers: {q_hat: 1}
        - coefficient: 3417.1170764158833
          powers: {q_hat: 2}
        - coefficient: -171.36163675384626
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -172586.5781828978
          powers: {alpha: 2, q_hat: 2}
        - coefficient: 9772.642594750432
          powers: {alpha: 1, q_hat: 2}
        - coefficient: -28257.14818856628
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -52.71595285187699
          powers: {q_hat: 1}
        - coefficient: 1045.6077856737993
          powers: {q_hat: 2}
        - coefficient: -23300.39022915665
          powers: {alpha: 1, q_hat: 2}
        - coefficient: 2189.561808335619
          powers: {alpha: 2, q_hat: 1}
        - coefficient: 1622250.752640525
          powers: {alpha: 3, q_hat: 2}
        - coefficient: -14448.586997462044
          powers: {alpha: 3, q_hat: 1}
      - - coefficient: -42.42210413331013
          powers: {q_hat: 1}
        - coefficient: 43.382910757592455
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 2741.978242719052
          powers: {alpha: 3, q_hat: 1}
        - coefficient: 9989.293072740189
          powers: {alpha: 2, q_hat: 2}
        - coefficient: -522.873560394065
          powers: {alpha: 2, q_hat: 1}
        - coefficient: -126263.75823863636
          powers: {alpha: 3, q_hat: 2}
      - - coefficient: -35.71569770979668
          powers: {q_hat: 1}
        - coefficient: 8.799414680825967
          powers: {alpha: 1, q_hat: 1}
        - coefficient: -15.79107832248522
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -32.55438520115099
          powers: {q_hat: 1}
        - coefficient: -1.7451554413600792
          powers: {alpha: 1, q_hat: 1}
        - coefficient: 13.661557000603219
          powers: {alpha: 2, q_hat: 1}
      - - coefficient: -32.587274785565604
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
      - - coefficient: 0.22188757287584487
          powers: {beta: 1}
        - coefficient: -0.21191852631044136
          powers: {beta: 3}
      - - coefficient: 0.21723457247356714
          powers: {beta: 1}
        - coefficient: -0.2107582222733915
          powers: {beta: 3}
        - coefficient: -0.07318954600087266
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.20228452938667968
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.429706255519789
          powers: {alpha: 2, beta: 1}
        - coefficient: 2.1035625433772203
          powers: {alpha: 2, beta: 5}
      - - coefficient: 0.18978425240746352
          powers: {beta: 1}
        - coefficient: -0.20339768740372316
          powers: {beta: 3}
        - coefficient: 0.0014301090603440348
          powers: {alpha: 1, beta: 1}
        - coefficient: -3.1292442353668086
          powers: {alpha: 1, beta: 3}
        - coefficient: 8.36695135079431
          powers: {alpha: 2, beta: 1}
        - coefficient: -67.643656521924
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.06563435060264114
          powers: {beta: 5}
        - coefficient: 55.73789450259419
          powers: {alpha: 3, beta: 1}
        - coefficient: 87.98472424878909
          powers: {alpha: 2, beta: 5}
        - coefficient: 5.195000408238802
          powers: {alpha: 1, beta: 5}
        - coefficient: 334.1398203872098
          powers: {alpha: 3, beta: 5}
        - coefficient: -297.1411874394432
          powers: {alpha: 3, beta: 3}
        - coefficient: 3.0301242059874944e-12
          powers: {alpha: 3, beta: 4}
        - coefficient: -5.8744650459885445e-12
          powers: {alpha: 3, beta: 6}
      - - coefficient: 0.10138255800799778
          powers: {beta: 1}
        - coefficient: -0.23695186429863352
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.24316961451194563
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.008705220841903954
          powers: {beta: 3}
        - coefficient: 1.0258697172381992
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.037711033304880265
          powers: {alpha: 2, beta: 1}
        - coefficient: -28.218144555755526
          powers: {alpha: 2, beta: 5}
        - coefficient: 19.068334229173022
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.0019291385049470119
          powers: {beta: 5}
        - coefficient: -43.76444548454237
          powers: {alpha: 3, beta: 1}
        - coefficient: -275.4184569589922
          powers: {alpha: 3, beta: 5}
        - coefficient: 245.84597870454112
          powers: {alpha: 3, beta: 3}
        - coefficient: -1.9580493811793628e-14
          powers: {alpha: 1, beta: 6}
        - coefficient: 1.0306119607232252e-14
          powers: {alpha: 1, beta: 4}
      - - coefficient: 0.025736439963491186
          powers: {beta: 1}
        - coefficient: -0.8778770535556922
          powers: {alpha: 1, beta: 1}
        - coefficient: 0.2786119579109347
          powers: {beta: 3}
        - coefficient: 3.3247925138073375
          powers: {alpha: 1, beta: 3}
        - coefficient: -0.28305533516606407
          powers: {beta: 5}
        - coefficient: -3.0013181238120707
          powers: {alpha: 1, beta: 5}
        - coefficient: -14.266915790251613
          powers: {alpha: 2, beta: 3}
        - coefficient: -110.69724806904131
          powers: {alpha: 3, beta: 5}
        - coefficient: 20.316737484854805
          powers: {alpha: 2, beta: 5}
        - coefficient: -29.798299640658005
          powers: {alpha: 3, beta: 1}
        - coefficient: 144.3797031397754
          powers: {alpha: 3, beta: 3}
      - - coefficient: 0.3649062957196187
          powers: {beta: 3}
        - coefficient: -0.14626669356176394
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.30553154039293684
          powers: {beta: 5}
        - coefficient: -0.03388419283018974
          powers: {beta: 1}
        - coefficient: 2.765820667697639
          powers: {alpha: 2, beta: 1}
        - coefficient: -1.3716856019717176
          powers: {alpha: 2, beta: 3}
        - coefficient: 85.11418565526837
          powers: {alpha: 3, beta: 5}
        - coefficient: -14.980973603315405
          powers: {alpha: 3, beta: 1}
        - coefficient: -8.26288528544886
          powers: {alpha: 2, beta: 5}
      - - coefficient: 0.20097751638421996
          powers: {beta: 3}
        - coefficient: -0.11136120952327046
          powers: {alpha: 1, beta: 5}
        - coefficient: 2.817044074515083
          powers: {alpha: 2, beta: 3}
        - coefficient: -0.01699380341325359
          powers: {beta: 1}
        - coefficient: -0.1306581321691257
          powers: {beta: 5}
        - coefficient: 49.89532204654661
          powers: {alpha: 3, beta: 3}
        - coefficient: -5.073793750233582
          powers: {alpha: 2, beta: 5}
        - coefficient: -0.0046314135663516436
          powers: {alpha: 1, beta: 1}
        - coefficient: -90.32098787203056
          powers: {alpha: 3, beta: 5}
      - - coefficient: -0.2703453682791284
          powers: {beta: 5}
        - coefficient: -8.640742170541612
          powers: {alpha: 3, beta: 1}
        - coefficient: 3.840534791617412
          powers: {alpha: 3, beta: 3}
        - coefficient: -0.8758062868103957
          powers: {alpha: 2, beta: 1}
        - coefficient: -9.668501413776015
          powers: {alpha: 2, beta: 3}
        - coefficient: 0.28864910615807005
          powers: {beta: 3}
        - coefficient: -0.2069449774524637
          powers: {alpha: 1, beta: 1}
        - coefficient: -0.7791829434656585
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.022850693289365863
          powers: {beta: 1}
        - coefficient: 20.038049112095923
          powers: {alpha: 2, beta: 5}
        - coefficient: 0.8303646425195076
          powers: {alpha: 1, beta: 3}
        - coefficient: 13.512061224461933
          powers: {alpha: 3, beta: 5}
        - coefficient: -1.374883749507679e-15
          powers: {alpha: 1, beta: 6}
        - coefficient: -9.795075736271366e-18
          powers: {beta: 2}
      - - coefficient: -59.225456350150104
          powers: {alpha: 2, beta: 5}
        - coefficient: -5.05162874745269
          powers: {alpha: 2, beta: 1}
        - coefficient: 44.85856777812505
          powers: {alpha: 2, beta: 3}
        - coefficient: -218.0957385100329
          powers: {alpha: 3, beta: 5}
        - coefficient: -1.2357394205769616
          powers: {alpha: 1, beta: 1}
        - coefficient: 3.588392383148523
          powers: {alpha: 1, beta: 3}
        - coefficient: -2.205570599591702
          powers: {alpha: 1, beta: 5}
        - coefficient: 0.22781692210125307
          powers: {beta: 5}
        - coefficient: -0.08528746783610416
          powers: {beta: 1}
        - coefficient: 151.51923499748023
          powers: {alpha: 3, beta: 3}
        - coefficient: 0.12033931036357076
          powers: {beta: 3}
        - coefficient: -8.280915331677532
          powers: {alpha: 3, beta: 1}
        - coefficient: 1.0211434489584906e-15
          powers: {alpha: 1, beta: 4}
        - coefficient: 4.217535612842434e-14
          powers: {alpha: 2, beta: 6}
      - - coefficient: -4.159448604524194
          powers: {beta: 5}
        - coefficient: -0.651417231466327
          powers: {beta: 1}
        - coefficient: 3.8205946577541336
          powers: {beta: 3}
        - coefficient: 5.652966672231621
          powers: {alpha: 1, beta: 3}
        - coefficient: 18.176794006129676
          powers: {alpha: 2, beta: 1}
        - coefficient: -7.576509685971668
          powers: {alpha: 1, beta: 5}
        - coefficient: -0.5797526106867297
          powers: {alpha: 1, beta: 1}
        - coefficient: 188.00585786005914
          powers: {alpha: 2, beta: 5}
        - coefficient: -146.35815609616307
          powers: {alpha: 2, beta: 3}
        - coefficient: -532.65112351079
          powers: {alpha: 3, beta: 3}
        - coefficient: 73.40215940071491
          powers: {alpha: 3, beta: 1}
        - coefficient: 687.4251624211407
          powers: {alpha: 3, beta: 5}
        - coefficient: 2.4293508942263443e-16
          powers: {beta: 4}
        - coefficient: 1.223773482512395e-14
          powers: {alpha: 1, beta: 6}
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
      - - coefficient: -0.17009692216810204
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.02020536612347451
          powers: {beta: 2, aileron: 1}
      - - coefficient: -0.058541086379029036
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.011062319004004548
          powers: {aileron: 1}
        - coefficient: -0.21732648354532458
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.3516499000138855
          powers: {beta: 4, aileron: 1}
      - - coefficient: -0.09496498743762592
          powers: {alpha: 1, aileron: 1}
        - coefficient: 0.5066128416212566
          powers: {alpha: 1, beta: 2, aileron: 1}
      - []
      - - coefficient: -1.9474363153535874
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.15194643814428976
          powers: {alpha: 1, aileron: 1}
      - - coefficient: -11.11010376218142
          powers: {alpha: 2, aileron: 1}
        - coefficient: -0.2713742289494215
          powers: {aileron: 1}
        - coefficient: -2.840076153258034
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
      - - coefficient: 0.8893801214100714
          powers: {beta: 5, aileron: 1}
        - coefficient: -2.378946988313017
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 39.734600687700166
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -6.522869834307025
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 601.1497972124182
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 0.6568421251329175
          powers: {beta: 3, aileron: 1}
        - coefficient: 4.004729518342746
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.9585093206861364
          powers: {beta: 5, aileron: 1}
        - coefficient: -857.223256597679
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -3.008020590776743
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 509.9146680981349
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -19.786538058394253
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.45775135338994405
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.5156226757622311
          powers: {beta: 5, aileron: 1}
      - - coefficient: 0.44910693764025905
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.8542295426866446
          powers: {beta: 5, aileron: 1}
        - coefficient: -13.6664172239485
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -152.24552461301323
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2.5556447935745292
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.9690024902742072
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.6048735167577716
          powers: {beta: 3, aileron: 1}
      - - coefficient: 0.6645364197843018
          powers: {beta: 3, aileron: 1}
        - coefficient: -366.58513045105565
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -3406.5016406127543
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -307.08079146004445
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.18511783209456398
          powers: {beta: 1, aileron: 1}
        - coefficient: -19.86845086307514
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 191.93415635789034
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -2.0463428011958045
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -0.8920360602264557
          powers: {beta: 5, aileron: 1}
        - coefficient: 2351.5913523696486
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -151.70422048037494
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 76.85934426339027
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4023.43007929905
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -2.438200961160649
          powers: {beta: 3, aileron: 1}
        - coefficient: -7022.090085615391
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -148.83774444005937
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 110.52373150196219
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 6.850263560397922
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -34.05664136094401
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 40.405974469776645
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 2.3891012215996557
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.22368603827129224
          powers: {beta: 1, aileron: 1}
      - - coefficient: 5.269303664351615
          powers: {beta: 1, aileron: 1}
        - coefficient: 34.703015641119144
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -17.78150758633293
          powers: {beta: 3, aileron: 1}
        - coefficient: -43.48578240646645
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 218.22636266191085
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -43.897918842454835
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 222.2268153102707
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 19.113960800576212
          powers: {beta: 5, aileron: 1}
        - coefficient: -275.7236198877025
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -20.073762579952174
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 7.8796254547602524
          powers: {beta: 1, aileron: 1}
        - coefficient: 105.86444744638368
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -6.097267697736487
          powers: {beta: 5, aileron: 1}
        - coefficient: -351.8450636650776
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 4729.882312097374
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -43.06714295168324
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -1791.8205175525466
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 1111.2448742482497
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -2111.043585086816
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
      - - coefficient: -0.8893801214100714
          powers: {beta: 5, aileron: 1}
        - coefficient: 2.378946988313017
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -39.734600687700166
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 6.522869834307025
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -601.1497972124182
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: -0.6568421251329175
          powers: {beta: 3, aileron: 1}
        - coefficient: -4.004729518342746
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.9585093206861364
          powers: {beta: 5, aileron: 1}
        - coefficient: 857.223256597679
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 3.008020590776743
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -509.9146680981349
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 19.786538058394253
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.45775135338994405
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.5156226757622311
          powers: {beta: 5, aileron: 1}
      - - coefficient: -0.44910693764025905
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.8542295426866446
          powers: {beta: 5, aileron: 1}
        - coefficient: 13.6664172239485
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 152.24552461301323
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2.5556447935745292
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.9690024902742072
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.6048735167577716
          powers: {beta: 3, aileron: 1}
      - - coefficient: -0.6645364197843018
          powers: {beta: 3, aileron: 1}
        - coefficient: 366.58513045105565
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 3406.5016406127543
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 307.08079146004445
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.18511783209456398
          powers: {beta: 1, aileron: 1}
        - coefficient: 19.86845086307514
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -191.93415635789034
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 2.0463428011958045
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 0.8920360602264557
          powers: {beta: 5, aileron: 1}
        - coefficient: -2351.5913523696486
          powers: {alpha: 3, beta: 3, aileron: 1}
      - - coefficient: 151.70422048037494
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -76.85934426339027
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4023.43007929905
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 2.438200961160649
          powers: {beta: 3, aileron: 1}
        - coefficient: 7022.090085615391
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 148.83774444005937
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -110.52373150196219
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -6.850263560397922
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 34.05664136094401
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -40.405974469776645
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -2.3891012215996557
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.22368603827129224
          powers: {beta: 1, aileron: 1}
      - - coefficient: -5.269303664351615
          powers: {beta: 1, aileron: 1}
        - coefficient: -34.703015641119144
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 17.78150758633293
          powers: {beta: 3, aileron: 1}
        - coefficient: 43.48578240646645
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -218.22636266191085
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 43.897918842454835
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -222.2268153102707
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -19.113960800576212
          powers: {beta: 5, aileron: 1}
        - coefficient: 275.7236198877025
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 20.073762579952174
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -7.8796254547602524
          powers: {beta: 1, aileron: 1}
        - coefficient: -105.86444744638368
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 6.097267697736487
          powers: {beta: 5, aileron: 1}
        - coefficient: 351.8450636650776
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -4729.882312097374
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 43.06714295168324
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 1791.8205175525466
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -1111.2448742482497
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 2111.043585086816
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
      - - coefficient: 5.389241985189635
          powers: {alpha: 2, beta: 2, aileron: 1}
      - - coefficient: 0.029693531906188845
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.2405656654192992
          powers: {alpha: 1, beta: 2, aileron: 1}
      - - coefficient: 0.0632952946514663
          powers: {beta: 2, aileron: 1}
      - - coefficient: 0.0912395829541656
          powers: {beta: 2, aileron: 1}
        - coefficient: -0.08723428230580368
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -0.13487018513392626
          powers: {beta: 4, aileron: 1}
      - - coefficient: 15.851499225423357
          powers: {alpha: 3, aileron: 1}
        - coefficient: 0.004769046591181361
          powers: {aileron: 1}
        - coefficient: -1.866023089826548
          powers: {alpha: 1, beta: 2, aileron: 1}
        - coefficient: -0.012285475306188537
          powers: {alpha: 1, aileron: 1}
        - coefficient: 6.911384225529015
          powers: {alpha: 1, beta: 4, aileron: 1}
        - coefficient: -7.068783327258443
          powers: {alpha: 1, beta: 6, aileron: 1}
      - - coefficient: -0.022966992554496312
          powers: {beta: 2, aileron: 1}
        - coefficient: 0.0048536776846079925
          powers: {aileron: 1}
      - - coefficient: 2.1842717660112365
          powers: {alpha: 2, aileron: 1}
      - - coefficient: 0.1188509062158188
          powers: {aileron: 1}
        - coefficient: 0.661204333696116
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
      - - coefficient: 3.6200818598477102
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.20445542911793785
          powers: {beta: 5, aileron: 1}
      - - coefficient: 6.357063836970764
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -3.0035791070330835
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 0.1565066783562298
          powers: {beta: 5, aileron: 1}
        - coefficient: -20.879439586436057
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -2.485173293942787
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.6193117876824306
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.31287206187913913
          powers: {beta: 3, aileron: 1}
        - coefficient: -409.9172325565286
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 5.7437732110466735
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: 10.899905229131644
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.29764031146745534
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 9.714242409572563
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 0.18265148083820515
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.3330967581677985
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.22712943818027576
          powers: {beta: 5, aileron: 1}
        - coefficient: 1.0282466271292807
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 3.839233778200469
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -0.39931612659886967
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: 0.2819227852566233
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.9569697186992305
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 57.02081283964735
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -3.371347368248823
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 3.6635909883112783
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.008611254390919112
          powers: {beta: 1, aileron: 1}
      - - coefficient: 92.09011837626399
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 15.661223172208967
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 0.3060897150686701
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.7484451262192308
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -256.959711569012
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 387.5716201098158
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 0.011552124666738875
          powers: {beta: 1, aileron: 1}
        - coefficient: -3.2100634208580625
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -2761.9173605027436
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 4860.839318075669
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: -1.5450428819683606
          powers: {beta: 1, aileron: 1}
        - coefficient: -15.037341731958618
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -8.486184823765894
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 494.947944151839
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -2828.080184788135
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 3095.328647107494
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: 14.601940579892423
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 116.88476303956588
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -278.79176910330744
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: 4.562796810984557
          powers: {beta: 3, aileron: 1}
        - coefficient: -6.026642732653392
          powers: {beta: 5, aileron: 1}
      - - coefficient: 1.0381961419913077
          powers: {beta: 1, aileron: 1}
        - coefficient: 35.7572098740145
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 62.86298637678924
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: 434.66435310649547
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -170.59046403541382
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -28.690244511815845
          powers: {beta: 3, aileron: 1}
        - coefficient: 91.1351196691888
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 35.27541134835158
          powers: {beta: 5, aileron: 1}
        - coefficient: 180.0681561292822
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -534.581118706332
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
      - - coefficient: -3.6200818598477102
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 0.20445542911793785
          powers: {beta: 5, aileron: 1}
      - - coefficient: -6.357063836970764
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 3.0035791070330835
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -0.1565066783562298
          powers: {beta: 5, aileron: 1}
        - coefficient: 20.879439586436057
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: 2.485173293942787
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.6193117876824306
          powers: {beta: 5, aileron: 1}
        - coefficient: 0.31287206187913913
          powers: {beta: 3, aileron: 1}
        - coefficient: 409.9172325565286
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -5.7437732110466735
          powers: {alpha: 2, beta: 1, aileron: 1}
      - - coefficient: -10.899905229131644
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.29764031146745534
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -9.714242409572563
          powers: {alpha: 2, beta: 3, aileron: 1}
      - - coefficient: -0.18265148083820515
          powers: {beta: 5, aileron: 1}
        - coefficient: -0.3330967581677985
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.22712943818027576
          powers: {beta: 5, aileron: 1}
        - coefficient: -1.0282466271292807
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -3.839233778200469
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 0.39931612659886967
          powers: {alpha: 1, beta: 5, aileron: 1}
      - - coefficient: -0.2819227852566233
          powers: {beta: 3, aileron: 1}
        - coefficient: 0.9569697186992305
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -57.02081283964735
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: 3.371347368248823
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -3.6635909883112783
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: -0.008611254390919112
          powers: {beta: 1, aileron: 1}
      - - coefficient: -92.09011837626399
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: -15.661223172208967
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -0.3060897150686701
          powers: {beta: 3, aileron: 1}
        - coefficient: -0.7484451262192308
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 256.959711569012
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -387.5716201098158
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -0.011552124666738875
          powers: {beta: 1, aileron: 1}
        - coefficient: 3.2100634208580625
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 2761.9173605027436
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -4860.839318075669
          powers: {alpha: 3, beta: 5, aileron: 1}
      - - coefficient: 1.5450428819683606
          powers: {beta: 1, aileron: 1}
        - coefficient: 15.037341731958618
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: 8.486184823765894
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -494.947944151839
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 2828.080184788135
          powers: {alpha: 3, beta: 3, aileron: 1}
        - coefficient: -3095.328647107494
          powers: {alpha: 3, beta: 5, aileron: 1}
        - coefficient: -14.601940579892423
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: -116.88476303956588
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: 278.79176910330744
          powers: {alpha: 2, beta: 5, aileron: 1}
        - coefficient: -4.562796810984557
          powers: {beta: 3, aileron: 1}
        - coefficient: 6.026642732653392
          powers: {beta: 5, aileron: 1}
      - - coefficient: -1.0381961419913077
          powers: {beta: 1, aileron: 1}
        - coefficient: -35.7572098740145
          powers: {alpha: 1, beta: 1, aileron: 1}
        - coefficient: -62.86298637678924
          powers: {alpha: 2, beta: 1, aileron: 1}
        - coefficient: -434.66435310649547
          powers: {alpha: 3, beta: 1, aileron: 1}
        - coefficient: 170.59046403541382
          powers: {alpha: 1, beta: 3, aileron: 1}
        - coefficient: 28.690244511815845
          powers: {beta: 3, aileron: 1}
        - coefficient: -91.1351196691888
          powers: {alpha: 2, beta: 3, aileron: 1}
        - coefficient: -35.27541134835158
          powers: {beta: 5, aileron: 1}
        - coefficient: -180.0681561292822
          powers: {alpha: 1, beta: 5, aileron: 1}
        - coefficient: 534.581118706332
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
    - kind: polynomial
      name: Cn_rudder+-10sat
      terms:
      - coefficient: 2.859396604958243
        powers: {alpha: 7, rudder: 1}
      - coefficient: 21.84700455100754
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -8.551836459419762
        powers: {alpha: 6, rudder: 1}
      - coefficient: -7.303100558492947
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: 8.418412321463794
        powers: {alpha: 5, rudder: 1}
      - coefficient: -0.06342665911882457
        powers: {rudder: 1}
      - coefficient: 7.470151177012875
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: -0.3736821952415587
        powers: {alpha: 1, beta: 2, rudder: 1}
      - coefficient: -21.886138944134007
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 0.27228540199320755
        powers: {beta: 2, rudder: 1}
      - coefficient: 0.10399821075073376
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: -2.768828789170545
        powers: {alpha: 4, rudder: 1}
      - coefficient: -0.23654129334842253
        powers: {beta: 4, rudder: 1}
      - coefficient: 0.10035269169336664
        powers: {alpha: 1, rudder: 1}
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
      name: Cn_rudder+-10pos
      terms:
      - coefficient: 156.05540329623005
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -445.51159225146176
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -26.213459171555954
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -4.956639942797245
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: -450.9841671151676
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -180.14628193585435
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 74.93731070293174
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 33.73899154456793
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: 0.1816461049735504
        powers: {beta: 3, rudder: 1}
      - coefficient: 142.95080664354282
        powers: {alpha: 3, beta: 5, rudder: 1}
      - coefficient: 372.03989749709837
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: -44.30902707590833
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: -60.648176854046056
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: -112.39647170123337
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: 17.23030227335576
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: 528.2315820312874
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
      name: Cn_rudder+-10neg
      terms:
      - coefficient: -156.05540329623005
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: 445.51159225146176
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: 26.213459171555954
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 4.956639942797245
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 450.9841671151676
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 180.14628193585435
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: -74.93731070293174
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: -33.73899154456793
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: -0.1816461049735504
        powers: {beta: 3, rudder: 1}
      - coefficient: -142.95080664354282
        powers: {alpha: 3, beta: 5, rudder: 1}
      - coefficient: -372.03989749709837
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: 44.30902707590833
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: 60.648176854046056
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 112.39647170123337
        powers: {alpha: 3, beta: 3, rudder: 1}
      - coefficient: -17.23030227335576
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -528.2315820312874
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
      name: Cn_rudder+-30sat
      terms:
      - coefficient: -0.1089114743140402
        powers: {rudder: 1}
      - coefficient: -1.4109340163422568
        powers: {alpha: 7, beta: 2, rudder: 1}
      - coefficient: -0.08651058155892229
        powers: {alpha: 1, rudder: 1}
      - coefficient: 2.3594489078881065
        powers: {alpha: 7, beta: 4, rudder: 1}
      - coefficient: 1.2446315199158857
        powers: {alpha: 4, beta: 4, rudder: 1}
      - coefficient: -0.5675983964843985
        powers: {alpha: 6, rudder: 1}
      - coefficient: 1.7653986743945251
        powers: {alpha: 5, rudder: 1}
      - coefficient: 0.08634616128610216
        powers: {beta: 2, rudder: 1}
      - coefficient: 5.255497030450797
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: -3.6973189315229256
        powers: {alpha: 6, beta: 4, rudder: 1}
      - coefficient: 0.6017705578916381
        powers: {alpha: 2, rudder: 1}
      - coefficient: -1.614920805433355
        powers: {alpha: 4, rudder: 1}
      - coefficient: -3.8813600313984526
        powers: {alpha: 4, beta: 2, rudder: 1}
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
      name: Cn_rudder+-30pos
      terms:
      - coefficient: 11.421360409785592
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: -74.82548335914267
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: 14.46636328260775
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: -287.0388191682528
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: -0.0917237878539672
        powers: {beta: 1, rudder: 1}
      - coefficient: -51.15216985663263
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 261.18389919373215
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: 82.37920907376603
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: -11.128757557748093
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: 2.5893639552923635
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 0.05754998184631706
        powers: {beta: 3, rudder: 1}
      - coefficient: -154.91759459814588
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: 348.12454407858525
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: 63.265995672450835
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: -317.76138382760087
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: -29.1271609861239
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: 142.54859609540918
        powers: {alpha: 4, beta: 3, rudder: 1}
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
      name: Cn_rudder+-30neg
      terms:
      - coefficient: -11.421360409785592
        powers: {alpha: 2, beta: 5, rudder: 1}
      - coefficient: 74.82548335914267
        powers: {alpha: 7, beta: 3, rudder: 1}
      - coefficient: -14.46636328260775
        powers: {alpha: 7, beta: 1, rudder: 1}
      - coefficient: 287.0388191682528
        powers: {alpha: 6, beta: 5, rudder: 1}
      - coefficient: 0.0917237878539672
        powers: {beta: 1, rudder: 1}
      - coefficient: 51.15216985663263
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: -261.18389919373215
        powers: {alpha: 6, beta: 3, rudder: 1}
      - coefficient: -82.37920907376603
        powers: {alpha: 7, beta: 5, rudder: 1}
      - coefficient: 11.128757557748093
        powers: {alpha: 2, beta: 3, rudder: 1}
      - coefficient: -2.5893639552923635
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: -0.05754998184631706
        powers: {beta: 3, rudder: 1}
      - coefficient: 154.91759459814588
        powers: {alpha: 4, beta: 5, rudder: 1}
      - coefficient: -348.12454407858525
        powers: {alpha: 5, beta: 5, rudder: 1}
      - coefficient: -63.265995672450835
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 317.76138382760087
        powers: {alpha: 5, beta: 3, rudder: 1}
      - coefficient: 29.1271609861239
        powers: {alpha: 4, beta: 1, rudder: 1}
      - coefficient: -142.54859609540918
        powers: {alpha: 4, beta: 3, rudder: 1}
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
      name: Cn_p_hat
      blend_input: alpha
      centers: [-0.08726646259971647, 0.06981317007977318, 0.19198621771937624, 0.29670597283903605, 0.4188790204786391,
        0.5585053606381855, 0.7330382858376184, 0.9424777960769379, 1.1868238913561442, 1.4835298641951802]
      centered: true
      pieces:
      - - coefficient: 154.42676705588426
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -0.039510695912667794
          powers: {p_hat: 1}
        - coefficient: -20.473587556173154
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -100.05260986869182
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -0.5998986098164603
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -4.957467112011969
          powers: {p_hat: 3}
        - coefficient: -18.713779277709328
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 3525.226256903276
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 401.0537736472838
          powers: {p_hat: 5}
        - coefficient: 4.1017382875292006
          powers: {alpha: 1, p_hat: 4}
        - coefficient: 37.56378943576917
          powers: {alpha: 2, p_hat: 4}
      - - coefficient: 0.3973063237094513
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -406.98301236017085
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -24.424184350242633
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 0.07347881909355693
          powers: {p_hat: 1}
        - coefficient: -2.771910566561827
          powers: {p_hat: 3}
        - coefficient: 64508.384532144104
          powers: {alpha: 2, p_hat: 5}
        - coefficient: 153.39702145841696
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 187348.27846276274
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 6.462110237093982
          powers: {p_hat: 4}
        - coefficient: -611.6987362314414
          powers: {alpha: 2, p_hat: 4}
      - - coefficient: 0.018275279778020265
          powers: {p_hat: 1}
        - coefficient: 33.418379191633946
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 17.79982423770896
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 23955.74440557544
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 1.1257663034016077
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 9.555344871188163
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 5.886294236905828
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -326104.58510869456
          powers: {alpha: 3, p_hat: 5}
        - coefficient: -90026.4774851671
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -28.133993688044775
          powers: {alpha: 1, p_hat: 4}
      - - coefficient: 1.3744549021357202
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 24487.398535210603
          powers: {p_hat: 7}
        - coefficient: -9.982386325166695
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 148.9617763980878
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -150.55316111705574
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -9076.696487042322
          powers: {alpha: 1, p_hat: 5}
        - coefficient: -87.18398239797753
          powers: {alpha: 2, p_hat: 2}
        - coefficient: 0.3085244902992945
          powers: {p_hat: 2}
        - coefficient: 8.666281735209466
          powers: {p_hat: 3}
        - coefficient: -885.8508554615603
          powers: {p_hat: 5}
      - - coefficient: -1.853126655012866
          powers: {alpha: 1, p_hat: 1}
        - coefficient: 88.49931327448138
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 18.01110600357379
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 27.51476387949891
          powers: {p_hat: 3}
        - coefficient: -950290.2344376013
          powers: {alpha: 3, p_hat: 5}
        - coefficient: 35.962228143289714
          powers: {alpha: 2, p_hat: 2}
        - coefficient: -0.32814586706485305
          powers: {p_hat: 2}
        - coefficient: -0.06869321785635724
          powers: {p_hat: 1}
        - coefficient: -1875.6973257404366
          powers: {p_hat: 5}
        - coefficient: 182.58710242717152
          powers: {alpha: 3, p_hat: 1}
      - - coefficient: -0.19910433766422655
          powers: {p_hat: 1}
        - coefficient: 43.095425494114835
          powers: {p_hat: 3}
        - coefficient: -30.32167334961612
          powers: {alpha: 3, p_hat: 1}
        - coefficient: -22.309276460147753
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 0.4977232611401664
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -2496.790377400385
          powers: {p_hat: 5}
        - coefficient: 2.379607540857567
          powers: {alpha: 1, p_hat: 2}
        - coefficient: -92.876167709001
          powers: {alpha: 3, p_hat: 2}
        - coefficient: -1012.2300590728557
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 14408386.296467245
          powers: {alpha: 2, p_hat: 7}
      - - coefficient: -0.048102577730271906
          powers: {p_hat: 1}
        - coefficient: -100557.19572623039
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -103.55812360244725
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 4553.197503442929
          powers: {alpha: 1, p_hat: 5}
        - coefficient: 16560.751602515422
          powers: {alpha: 3, p_hat: 3}
        - coefficient: -4.871429365292785
          powers: {alpha: 1, p_hat: 2}
        - coefficient: 620634.3051497904
          powers: {alpha: 3, p_hat: 6}
        - coefficient: 1295.9385349661509
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 21.855798021184416
          powers: {alpha: 2, p_hat: 1}
        - coefficient: -0.7888708547144195
          powers: {alpha: 1, p_hat: 1}
      - - coefficient: 0.2923501805913412
          powers: {alpha: 1, p_hat: 1}
        - coefficient: -7.7200308366195305
          powers: {alpha: 2, p_hat: 1}
        - coefficient: 40030.134364607096
          powers: {alpha: 1, p_hat: 6}
        - coefficient: 561078.8490374112
          powers: {alpha: 2, p_hat: 6}
        - coefficient: 150.2911323100685
          powers: {alpha: 3, p_hat: 1}
        - coefficient: 523.8863110619058
          powers: {p_hat: 5}
        - coefficient: 113.26995828211429
          powers: {alpha: 1, p_hat: 3}
        - coefficient: 165.16087832881672
          powers: {p_hat: 6}
        - coefficient: -1287029.5161632614
          powers: {alpha: 3, p_hat: 6}
        - coefficient: 12111.454809871842
          powers: {p_hat: 7}
      - - coefficient: 90.14923556751357
          powers: {p_hat: 3}
        - coefficient: -11870.93354871736
          powers: {alpha: 2, p_hat: 3}
        - coefficient: 17886.17032043516
          powers: {p_hat: 6}
        - coefficient: -1923169.5699028678
          powers: {alpha: 2, p_hat: 6}
        - coefficient: -5917.566894224727
          powers: {p_hat: 5}
        - coefficient: -337986.47400958836
          powers: {alpha: 1, p_hat: 6}
        - coefficient: -905.4108238298833
          powers: {alpha: 1, p_hat: 3}
        - coefficient: -32831.11422298691
          powers: {alpha: 3, p_hat: 3}
        - coefficient: 90952.35942999944
          powers: {alpha: 2, p_hat: 5}
        - coefficient: -2896384.5609101006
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
      - - coefficient: -0.3692948291930954
          powers: {r_hat: 1}
        - coefficient: 29.32493153914169
          powers: {r_hat: 3}
        - coefficient: -83.59030621676948
          powers: {r_hat: 4}
        - coefficient: -12.054066836108982
          powers: {alpha: 1, r_hat: 3}
      - - coefficient: -0.3857047732189272
          powers: {r_hat: 1}
        - coefficient: 25.964504131046432
          powers: {r_hat: 3}
        - coefficient: -86.57026729961842
          powers: {r_hat: 4}
        - coefficient: -42.58967168763364
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 72113.71720761943
          powers: {alpha: 3, r_hat: 4}
        - coefficient: 461370.9420114345
          powers: {alpha: 2, r_hat: 6}
        - coefficient: -15.312771821278945
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -4940563.464747928
          powers: {alpha: 2, r_hat: 7}
      - - coefficient: -0.4088023740253572
          powers: {r_hat: 1}
        - coefficient: 21.037436237339673
          powers: {r_hat: 3}
        - coefficient: -187.7975590977483
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -62.148288100604105
          powers: {r_hat: 4}
        - coefficient: 944.2538252117632
          powers: {alpha: 1, r_hat: 4}
        - coefficient: 1620.2820026755853
          powers: {r_hat: 6}
        - coefficient: -0.7713480800518855
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -9508.457905610683
          powers: {alpha: 3, r_hat: 4}
        - coefficient: 156.824291941241
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 10508.749265324039
          powers: {alpha: 1, r_hat: 5}
      - - coefficient: -0.4379421557472392
          powers: {r_hat: 1}
        - coefficient: 15.268363619833043
          powers: {r_hat: 3}
        - coefficient: 3.954911115153505
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -5.960599683891732
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 83521.72023703676
          powers: {alpha: 3, r_hat: 4}
        - coefficient: -5106.0343342577125
          powers: {alpha: 2, r_hat: 4}
        - coefficient: 0.3260749778019329
          powers: {alpha: 1, r_hat: 1}
      - - coefficient: -0.3264980335308933
          powers: {r_hat: 1}
        - coefficient: 107.90832984913119
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 683.3394296551724
          powers: {r_hat: 5}
        - coefficient: -3956.9530630731456
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 2854.583729124693
          powers: {alpha: 1, r_hat: 5}
        - coefficient: -424.2313410383848
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: -0.17771558338283094
          powers: {r_hat: 1}
        - coefficient: 1530.2271326809228
          powers: {r_hat: 5}
        - coefficient: -144.84608842741093
          powers: {alpha: 1, r_hat: 3}
        - coefficient: -26.737788517297883
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 902893.8110268747
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 24337.09785591206
          powers: {alpha: 3, r_hat: 3}
        - coefficient: 2.767777164405415
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -371.71341934310084
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -60391652.61563619
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -16.313063043356124
          powers: {r_hat: 3}
      - - coefficient: -0.39813882452046956
          powers: {r_hat: 1}
        - coefficient: 23.929609887049924
          powers: {r_hat: 3}
        - coefficient: -5.835182733217145
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -75.02101167332673
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 571.4192792562019
          powers: {alpha: 1, r_hat: 3}
        - coefficient: 4355121.89113436
          powers: {alpha: 3, r_hat: 5}
        - coefficient: 3.173080863507507
          powers: {alpha: 2, r_hat: 1}
        - coefficient: -0.19101700912879252
          powers: {r_hat: 2}
        - coefficient: -667106.9051964779
          powers: {alpha: 1, r_hat: 7}
        - coefficient: -305508904.0021488
          powers: {alpha: 3, r_hat: 7}
      - - coefficient: -0.6819435157459862
          powers: {r_hat: 1}
        - coefficient: 120.9076203207214
          powers: {r_hat: 3}
        - coefficient: 18.242303864536417
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 415680.85302820767
          powers: {r_hat: 7}
        - coefficient: -1661901.449233572
          powers: {alpha: 1, r_hat: 7}
        - coefficient: 2.224551152998788
          powers: {alpha: 1, r_hat: 1}
        - coefficient: -94.75857245388333
          powers: {alpha: 3, r_hat: 1}
        - coefficient: 79824615.21210161
          powers: {alpha: 3, r_hat: 7}
        - coefficient: -11903.67863036869
          powers: {r_hat: 5}
        - coefficient: -1915.1712972476562
          powers: {alpha: 2, r_hat: 3}
      - - coefficient: -0.4431329674711158
          powers: {r_hat: 1}
        - coefficient: 1.9365698960578692
          powers: {alpha: 3, r_hat: 1}
        - coefficient: -3995.065480172123
          powers: {alpha: 3, r_hat: 5}
        - coefficient: 977801.1956739823
          powers: {r_hat: 7}
        - coefficient: 176.47421731287102
          powers: {r_hat: 3}
        - coefficient: -25479.381585892537
          powers: {r_hat: 5}
        - coefficient: -0.35009187783348766
          powers: {alpha: 2, r_hat: 1}
        - coefficient: 1302.883397697661
          powers: {alpha: 2, r_hat: 5}
        - coefficient: 14.243961838300322
          powers: {alpha: 3, r_hat: 2}
        - coefficient: -1.9664245163523417
          powers: {alpha: 2, r_hat: 2}
      - - coefficient: -0.428988396096319
          powers: {r_hat: 1}
        - coefficient: 913562.7366945196
          powers: {r_hat: 7}
        - coefficient: 166.70160094137574
          powers: {r_hat: 3}
        - coefficient: -23986.253527432327
          powers: {r_hat: 5}
        - coefficient: -0.07989619118485398
          powers: {r_hat: 2}
        - coefficient: 15.990012387963528
          powers: {r_hat: 4}
        - coefficient: -788.256969375079
          powers: {r_hat: 6}
        - coefficient: -317796.45897586585
          powers: {alpha: 2, r_hat: 7}
        - coefficient: -1480556.2746457022
          powers: {alpha: 3, r_hat: 7}
        - coefficient: -11647.002478224991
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
      - coefficient: -0.0036238240784720903
        powers: {}
      - coefficient: -0.15405876082908562
        powers: {alpha: 2}
      - coefficient: 15.943895018083001
        powers: {alpha: 6}
      - coefficient: 0.0826320154783315
        powers: {alpha: 3}
      - coefficient: -18.095443917959553
        powers: {alpha: 5}
      - coefficient: -0.10024201137255712
        powers: {beta: 2}
      - coefficient: 5.541033818934207
        powers: {alpha: 4}
      - coefficient: 1.0876768212308974
        powers: {beta: 4}
      - coefficient: 0.5052714400330284
        powers: {alpha: 1, beta: 2}
      - coefficient: 7.1357397737627695
        powers: {alpha: 2, beta: 2}
      - coefficient: -9.137961084031438
        powers: {alpha: 1, beta: 4}
      - coefficient: -65.71362201927275
        powers: {alpha: 2, beta: 4}
      - coefficient: -0.00238105325142692
        powers: {alpha: 1}
      - coefficient: -832.7274907013727
        powers: {alpha: 6, beta: 2}
      - coefficient: 317.9305914287569
        powers: {alpha: 3, beta: 4}
      - coefficient: 904.177412165254
        powers: {alpha: 5, beta: 2}
      - coefficient: -258.9519512665474
        powers: {alpha: 4, beta: 2}
      - coefficient: 1299.1684866807773
        powers: {alpha: 4, beta: 4}
      - coefficient: 6774.472787529016
        powers: {alpha: 6, beta: 4}
      - coefficient: -6621.134144426219
        powers: {alpha: 5, beta: 4}
      - coefficient: -8.002553613761483
        powers: {alpha: 3, beta: 2}
      - coefficient: -8.825729171073334e-14
        powers: {alpha: 6, beta: 1}
      - coefficient: -5.632821912431473e-17
        powers: {beta: 1}
      - coefficient: 2.255560646081153e-15
        powers: {beta: 3}
      - coefficient: 4.350416809232747e-12
        powers: {alpha: 6, beta: 3}
      - coefficient: 2.760587228757125e-16
        powers: {alpha: 1, beta: 1}
      - coefficient: 2.7015669858242243e-14
        powers: {alpha: 5, beta: 1}
      - coefficient: -3.1162016840942303e-14
        powers: {alpha: 1, beta: 3}
      - coefficient: 9.685378451035383e-13
        powers: {alpha: 3, beta: 3}
      - coefficient: -2.6881542421586154e-12
        powers: {alpha: 4, beta: 3}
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
      - coefficient: 0.0815836056593728
        powers: {rudder: 2}
      - coefficient: -1.1325805943887077
        powers: {alpha: 2, rudder: 2}
      - coefficient: -0.05514663606610461
        powers: {beta: 1, rudder: 1}
      - coefficient: -4.909690381012862
        powers: {alpha: 2, beta: 1, rudder: 3}
      - coefficient: -26.98208745877033
        powers: {alpha: 6, rudder: 2}
      - coefficient: 13.201215840203924
        powers: {alpha: 3, rudder: 2}
      - coefficient: 463.93009112814286
        powers: {alpha: 6, beta: 1, rudder: 3}
      - coefficient: 0.7424667280763828
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: -190.75612967516398
        powers: {alpha: 6, rudder: 4}
      - coefficient: -0.15076988919153425
        powers: {alpha: 1, rudder: 2}
      - coefficient: 0.379349767762427
        powers: {alpha: 1, rudder: 4}
      - coefficient: -0.061223256917300656
        powers: {rudder: 4}
      - coefficient: -8.862594183575727
        powers: {alpha: 3, beta: 2, rudder: 2}
      - coefficient: 163.58199368055827
        powers: {alpha: 5, rudder: 4}
      - coefficient: -29.543372152532655
        powers: {alpha: 3, rudder: 4}
      - coefficient: -1.3652100217709178
        powers: {alpha: 1, beta: 3, rudder: 3}
      - coefficient: 5.805719294078433
        powers: {alpha: 5, beta: 2, rudder: 2}
      - coefficient: 23.453797532503575
        powers: {alpha: 4, beta: 2, rudder: 4}
      - coefficient: -45.67516777367944
        powers: {alpha: 4, rudder: 2}
      - coefficient: 5.500820482701709
        powers: {alpha: 2, rudder: 4}
      - coefficient: 79.47727987301101
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 0.07444532133364064
        powers: {beta: 1, rudder: 3}
      - coefficient: -0.027270566485328867
        powers: {alpha: 1, beta: 1, rudder: 1}
      - coefficient: 62.432331461612065
        powers: {alpha: 5, rudder: 2}
      - coefficient: -55.95291650275745
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 4.223511486463032
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -563.8301483808705
        powers: {alpha: 5, beta: 1, rudder: 3}
      - coefficient: 2.182329968782937
        powers: {alpha: 2, beta: 2, rudder: 2}
      - coefficient: -36.29658736352674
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
      - coefficient: -1.437174268066761
        powers: {alpha: 3, beta: 1}
      - coefficient: 1.012100284469068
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
      - coefficient: -0.21926224064640457
        powers: {r_hat: 1}
      - coefficient: -377.479159746594
        powers: {alpha: 6, r_hat: 1}
      - coefficient: 4.230541006990618
        powers: {r_hat: 3}
      - coefficient: 271.7468620334184
        powers: {alpha: 5, r_hat: 1}
      - coefficient: -19.223681059424134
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
      - coefficient: -0.22282731939759512
        powers: {r_hat: 1}
      - coefficient: 3363.129326908339
        powers: {alpha: 6, r_hat: 1}
      - coefficient: 1832.1187712169399
        powers: {alpha: 4, r_hat: 1}
      - coefficient: 1.986445425479115
        powers: {alpha: 1, r_hat: 1}
      - coefficient: -4325.8300316261875
        powers: {alpha: 5, r_hat: 1}
      - coefficient: -251.9789492317219
        powers: {alpha: 3, r_hat: 1}
      - coefficient: -6.125194409217076
        powers: {alpha: 2, r_hat: 1}
      - coefficient: 2.8748808285750916e-10
        powers: {r_hat: 5}
      - coefficient: -2.1639715292536897e-12
        powers: {r_hat: 3}
      - coefficient: -1.51114121331468e-08
        powers: {r_hat: 7}
      - coefficient: 1.656618922700333e-06
        powers: {alpha: 6, r_hat: 5}
      - coefficient: -1.5476288249514873e-05
        powers: {alpha: 3, r_hat: 7}
      - coefficient: 1.7849170083754215e-08
        powers: {alpha: 2, r_hat: 5}
      - coefficient: 6.922792319705895e-05
        powers: {alpha: 4, r_hat: 7}
      - coefficient: -6.327609998540073e-05
        powers: {alpha: 5, r_hat: 7}
      - coefficient: -2.672399442614402e-05
        powers: {alpha: 6, r_hat: 7}
      - coefficient: -9.681378000573255e-07
        powers: {alpha: 5, r_hat: 5}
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
      - coefficient: -0.3084686527963266
        powers: {rudder: 1}
      - coefficient: -0.9010730488820645
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.2534043297244492
        powers: {rudder: 3}
      - coefficient: -472.2471086727647
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 184.0073174286574
        powers: {alpha: 6, rudder: 1}
      - coefficient: 0.7297625756143863
        powers: {beta: 2, rudder: 1}
      - coefficient: -5.527916886602113
        powers: {alpha: 3, rudder: 1}
      - coefficient: -0.26508632644279134
        powers: {beta: 1, rudder: 2}
      - coefficient: 0.4862327452253057
        powers: {alpha: 1, beta: 1, rudder: 2}
      - coefficient: -0.958826727304357
        powers: {beta: 2, rudder: 3}
      - coefficient: -231.64991066447237
        powers: {alpha: 5, rudder: 1}
      - coefficient: 86.97693106715636
        powers: {alpha: 4, rudder: 1}
      - coefficient: -1.0642069173591713
        powers: {alpha: 3, rudder: 3}
      - coefficient: -3.7329576278642294
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 460.8489690911669
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 114.79290737231157
        powers: {alpha: 6, beta: 2, rudder: 3}
      - coefficient: -14.94062182494388
        powers: {alpha: 1, beta: 3, rudder: 4}
      - coefficient: 122.00025464735906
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
      - coefficient: -0.04906057159459038
        powers: {alpha: 2, rudder: 3}
      - coefficient: -0.07108427272456595
        powers: {beta: 1, rudder: 2}
      - coefficient: -87.14165096268596
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 0.04431724787066038
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.025823207556505752
        powers: {rudder: 3}
      - coefficient: 61.5667365381508
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 0.18488786778828895
        powers: {beta: 1, rudder: 4}
      - coefficient: 0.06675769514896991
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.28367866494245725
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -4.157694675246737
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
      - coefficient: -0.17703769214273368
        powers: {rudder: 2}
      - coefficient: -2.7594607807520766
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 0.5522254298133491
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
      - coefficient: -0.05149596420325694
        powers: {beta: 1}
      - coefficient: -1.3080181535890891
        powers: {alpha: 2, beta: 1}
      - coefficient: -0.6413233288309316
        powers: {beta: 3}
      - coefficient: 742.8633129007911
        powers: {alpha: 6, beta: 3}
      - coefficient: 3.4006119034277673
        powers: {alpha: 3, beta: 1}
      - coefficient: 24.65574723297423
        powers: {alpha: 2, beta: 3}
      - coefficient: -533.8614689620641
        powers: {alpha: 5, beta: 3}
      - coefficient: -4.228364789228671
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.10465148883204178
        powers: {alpha: 1, beta: 1}
      - coefficient: -2.8019928676689436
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
      - coefficient: 0.12306999567538683
        powers: {r_hat: 1}
      - coefficient: -8.824470768902303
        powers: {r_hat: 3}
      - coefficient: 18.46514814877979
        powers: {alpha: 1, r_hat: 3}
      - coefficient: 26.1855663897027
        powers: {r_hat: 4}
      - coefficient: -63.464646207731896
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
      - coefficient: 0.15867771750304335
        powers: {rudder: 1}
      - coefficient: 0.47507073157838775
        powers: {alpha: 2, rudder: 1}
      - coefficient: -0.12658767295061157
        powers: {rudder: 3}
      - coefficient: 0.2099907682211444
        powers: {beta: 1, rudder: 2}
      - coefficient: 2.1783074182882793
        powers: {alpha: 2, beta: 1, rudder: 2}
      - coefficient: -0.3715776470300633
        powers: {beta: 2, rudder: 1}
      - coefficient: -1.0933694883175322
        powers: {alpha: 1, beta: 2, rudder: 3}
      - coefficient: -143.38986989586007
        powers: {alpha: 6, rudder: 1}
      - coefficient: 8.202804895638687
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.15270150943759392
        powers: {alpha: 1, rudder: 3}
      - coefficient: 188.72813883207306
        powers: {alpha: 5, rudder: 1}
      - coefficient: -77.55546889123556
        powers: {alpha: 4, rudder: 1}
      - coefficient: -0.07997471078242553
        powers: {alpha: 1, rudder: 1}
      - coefficient: -2.99975305594732
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -0.3381256474470346
        powers: {beta: 1, rudder: 4}
      - coefficient: -635.4365556039409
        powers: {alpha: 6, beta: 1, rudder: 4}
      - coefficient: 0.6294599310405354
        powers: {beta: 2, rudder: 3}
      - coefficient: 959.959814350252
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -71.28564256859
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -7.460405576459465
        powers: {alpha: 3, rudder: 3}
      - coefficient: 119.56530603319214
        powers: {alpha: 6, rudder: 3}
      - coefficient: -54.52671462007155
        powers: {alpha: 4, beta: 1, rudder: 2}
      - coefficient: 0.9018646020364651
        powers: {alpha: 1, beta: 2, rudder: 1}
      - coefficient: -1306.2425536059704
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 567.0348943762195
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 387.12706483148645
        powers: {alpha: 5, beta: 1, rudder: 4}
      - coefficient: -148.39332195961592
        powers: {alpha: 5, rudder: 3}
      - coefficient: 59.088457071046655
        powers: {alpha: 4, rudder: 3}
      - coefficient: -7.122433926291417
        powers: {alpha: 2, beta: 1, rudder: 4}
      - coefficient: 83.72792657688746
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
      - coefficient: 1.9006525426874834
        powers: {beta: 4}
      - coefficient: -0.36997739275381075
        powers: {alpha: 1, beta: 2}
      - coefficient: -0.2415333237729384
        powers: {beta: 2}
      - coefficient: 0.0018311543758688725
        powers: {}
      - coefficient: 2.923132188873105
        powers: {alpha: 2, beta: 2}
      - coefficient: -10.826889732282051
        powers: {alpha: 2, beta: 4}
      - coefficient: -2.4720514038896066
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
      - coefficient: 0.0815836056593728
        powers: {rudder: 2}
      - coefficient: -1.1325805943887077
        powers: {alpha: 2, rudder: 2}
      - coefficient: -0.05514663606610461
        powers: {beta: 1, rudder: 1}
      - coefficient: -4.909690381012862
        powers: {alpha: 2, beta: 1, rudder: 3}
      - coefficient: -26.98208745877033
        powers: {alpha: 6, rudder: 2}
      - coefficient: 13.201215840203924
        powers: {alpha: 3, rudder: 2}
      - coefficient: 463.93009112814286
        powers: {alpha: 6, beta: 1, rudder: 3}
      - coefficient: 0.7424667280763828
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: -190.75612967516398
        powers: {alpha: 6, rudder: 4}
      - coefficient: -0.15076988919153425
        powers: {alpha: 1, rudder: 2}
      - coefficient: 0.379349767762427
        powers: {alpha: 1, rudder: 4}
      - coefficient: -0.061223256917300656
        powers: {rudder: 4}
      - coefficient: -8.862594183575727
        powers: {alpha: 3, beta: 2, rudder: 2}
      - coefficient: 163.58199368055827
        powers: {alpha: 5, rudder: 4}
      - coefficient: -29.543372152532655
        powers: {alpha: 3, rudder: 4}
      - coefficient: -1.3652100217709178
        powers: {alpha: 1, beta: 3, rudder: 3}
      - coefficient: 5.805719294078433
        powers: {alpha: 5, beta: 2, rudder: 2}
      - coefficient: 23.453797532503575
        powers: {alpha: 4, beta: 2, rudder: 4}
      - coefficient: -45.67516777367944
        powers: {alpha: 4, rudder: 2}
      - coefficient: 5.500820482701709
        powers: {alpha: 2, rudder: 4}
      - coefficient: 79.47727987301101
        powers: {alpha: 5, beta: 1, rudder: 1}
      - coefficient: 0.07444532133364064
        powers: {beta: 1, rudder: 3}
      - coefficient: -0.027270566485328867
        powers: {alpha: 1, beta: 1, rudder: 1}
      - coefficient: 62.432331461612065
        powers: {alpha: 5, rudder: 2}
      - coefficient: -55.95291650275745
        powers: {alpha: 6, beta: 1, rudder: 1}
      - coefficient: 4.223511486463032
        powers: {alpha: 3, beta: 1, rudder: 1}
      - coefficient: -563.8301483808705
        powers: {alpha: 5, beta: 1, rudder: 3}
      - coefficient: 2.182329968782937
        powers: {alpha: 2, beta: 2, rudder: 2}
      - coefficient: -36.29658736352674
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
      - coefficient: -3.0784026262071533
        powers: {alpha: 2, beta: 1}
      - coefficient: -288.4132961363515
        powers: {alpha: 4, beta: 3}
      - coefficient: 674.339254046558
        powers: {alpha: 5, beta: 3}
      - coefficient: 0.32799558466712914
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
      - coefficient: -0.5936877664635306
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
      - coefficient: -0.3084686527963266
        powers: {rudder: 1}
      - coefficient: -0.9010730488820645
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.2534043297244492
        powers: {rudder: 3}
      - coefficient: -472.2471086727647
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 184.0073174286574
        powers: {alpha: 6, rudder: 1}
      - coefficient: 0.7297625756143863
        powers: {beta: 2, rudder: 1}
      - coefficient: -5.527916886602113
        powers: {alpha: 3, rudder: 1}
      - coefficient: -0.26508632644279134
        powers: {beta: 1, rudder: 2}
      - coefficient: 0.4862327452253057
        powers: {alpha: 1, beta: 1, rudder: 2}
      - coefficient: -0.958826727304357
        powers: {beta: 2, rudder: 3}
      - coefficient: -231.64991066447237
        powers: {alpha: 5, rudder: 1}
      - coefficient: 86.97693106715636
        powers: {alpha: 4, rudder: 1}
      - coefficient: -1.0642069173591713
        powers: {alpha: 3, rudder: 3}
      - coefficient: -3.7329576278642294
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: 460.8489690911669
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 114.79290737231157
        powers: {alpha: 6, beta: 2, rudder: 3}
      - coefficient: -14.94062182494388
        powers: {alpha: 1, beta: 3, rudder: 4}
      - coefficient: 122.00025464735906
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
      - coefficient: 0.07004365040410247
        powers: {beta: 1}
      - coefficient: -0.2136850875376567
        powers: {alpha: 2, beta: 1}
      - coefficient: -0.2113339048820301
        powers: {beta: 3}
      - coefficient: 0.5956863291294087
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
      - coefficient: -0.049454753761008316
        powers: {r_hat: 1}
      - coefficient: -0.17223200133407443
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
      - coefficient: -0.04906057159459038
        powers: {alpha: 2, rudder: 3}
      - coefficient: -0.07108427272456595
        powers: {beta: 1, rudder: 2}
      - coefficient: -87.14165096268596
        powers: {alpha: 6, beta: 1, rudder: 2}
      - coefficient: 0.04431724787066038
        powers: {alpha: 2, rudder: 1}
      - coefficient: 0.025823207556505752
        powers: {rudder: 3}
      - coefficient: 61.5667365381508
        powers: {alpha: 5, beta: 1, rudder: 2}
      - coefficient: 0.18488786778828895
        powers: {beta: 1, rudder: 4}
      - coefficient: 0.06675769514896991
        powers: {beta: 2, rudder: 1}
      - coefficient: -0.28367866494245725
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -4.157694675246737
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
      - coefficient: 0.02789496815286693
        powers: {}
      - coefficient: -0.11971353410030128
        powers: {alpha: 2}
      - coefficient: 0.3664017927390123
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
      - coefficient: -0.17703769214273368
        powers: {rudder: 2}
      - coefficient: -2.7594607807520766
        powers: {alpha: 2, beta: 1, rudder: 1}
      - coefficient: 0.5522254298133491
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
      - coefficient: -0.3281591149395932
        powers: {beta: 1}
      - coefficient: 0.31930022936710856
        powers: {alpha: 2, beta: 1}
      - coefficient: -1861.6358821668678
        powers: {alpha: 6, beta: 3}
      - coefficient: 3262.355662620952
        powers: {alpha: 5, beta: 3}
      - coefficient: 0.18860684717559828
        powers: {alpha: 1, beta: 1}
      - coefficient: 351.5093465614596
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.30219230203954917
        powers: {beta: 3}
      - coefficient: -32.19551121687262
        powers: {alpha: 3, beta: 1}
      - coefficient: -1963.0702417997366
        powers: {alpha: 4, beta: 3}
      - coefficient: 398.3771471992642
        powers: {alpha: 3, beta: 3}
      - coefficient: 6.665270925300942
        powers: {alpha: 2, beta: 3}
      - coefficient: -488.73278087528746
        powers: {alpha: 5, beta: 1}
      - coefficient: 222.51886133790725
        powers: {alpha: 4, beta: 1}
      - coefficient: -6.164448850285764
        powers: {alpha: 1, beta: 3}
      - coefficient: -2.4811763583326626e-10
        powers: {alpha: 4, beta: 4}
      - coefficient: 6.000751480780509e-11
        powers: {alpha: 3, beta: 4}
      - coefficient: -4.408213439544159e-12
        powers: {alpha: 2, beta: 4}
      - coefficient: 3.962110835520851e-10
        powers: {alpha: 5, beta: 4}
      - coefficient: -2.0729959237319085e-10
        powers: {alpha: 6, beta: 4}
      - coefficient: -4.914554877994895e-14
        powers: {alpha: 1, beta: 4}
      - coefficient: 9.125647184031123e-15
        powers: {beta: 4}
      - coefficient: -1.187065662917038e-11
        powers: {alpha: 6, beta: 2}
      - coefficient: -2.1735189112401405e-12
        powers: {alpha: 4, beta: 2}
      - coefficient: 1.0260374430789693e-11
        powers: {alpha: 5, beta: 2}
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
      - coefficient: 0.3237365899314061
        powers: {r_hat: 1}
      - coefficient: -13.241496958553979
        powers: {r_hat: 3}
      - coefficient: 44.60547121743617
        powers: {alpha: 1, r_hat: 3}
      - coefficient: -527.3106869909312
        powers: {alpha: 6, r_hat: 3}
      - coefficient: 139.66513726318902
        powers: {r_hat: 4}
      - coefficient: -0.15027879838338398
        powers: {r_hat: 2}
      - coefficient: -114.00149214140215
        powers: {alpha: 6, r_hat: 1}
      - coefficient: -0.12568595344800929
        powers: {alpha: 1, r_hat: 1}
      - coefficient: 73249.13201045335
        powers: {alpha: 6, r_hat: 4}
      - coefficient: 0.27809407022218124
        powers: {alpha: 1, r_hat: 2}
      - coefficient: -149148.92120345874
        powers: {alpha: 5, r_hat: 4}
      - coefficient: 63.94019547599308
        powers: {alpha: 2, r_hat: 3}
      - coefficient: 230.90823413905989
        powers: {alpha: 5, r_hat: 1}
      - coefficient: 30.972552773150852
        powers: {alpha: 3, r_hat: 1}
      - coefficient: -149.56949676719307
        powers: {alpha: 4, r_hat: 1}
      - coefficient: 148094.66881518046
        powers: {r_hat: 7}
      - coefficient: -2148.8545837612915
        powers: {alpha: 1, r_hat: 5}
      - coefficient: -2584.8347270489053
        powers: {r_hat: 5}
      - coefficient: -4679.755309536609
        powers: {r_hat: 6}
      - coefficient: 10049.613503519993
        powers: {alpha: 1, r_hat: 6}
      - coefficient: -22369.98156188577
        powers: {alpha: 3, r_hat: 4}
      - coefficient: 98746.49791607542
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
      - coefficient: 0.15867771750304335
        powers: {rudder: 1}
      - coefficient: 0.47507073157838775
        powers: {alpha: 2, rudder: 1}
      - coefficient: -0.12658767295061157
        powers: {rudder: 3}
      - coefficient: 0.2099907682211444
        powers: {beta: 1, rudder: 2}
      - coefficient: 2.1783074182882793
        powers: {alpha: 2, beta: 1, rudder: 2}
      - coefficient: -0.3715776470300633
        powers: {beta: 2, rudder: 1}
      - coefficient: -1.0933694883175322
        powers: {alpha: 1, beta: 2, rudder: 3}
      - coefficient: -143.38986989586007
        powers: {alpha: 6, rudder: 1}
      - coefficient: 8.202804895638687
        powers: {alpha: 3, rudder: 1}
      - coefficient: 0.15270150943759392
        powers: {alpha: 1, rudder: 3}
      - coefficient: 188.72813883207306
        powers: {alpha: 5, rudder: 1}
      - coefficient: -77.55546889123556
        powers: {alpha: 4, rudder: 1}
      - coefficient: -0.07997471078242553
        powers: {alpha: 1, rudder: 1}
      - coefficient: -2.99975305594732
        powers: {alpha: 2, beta: 2, rudder: 1}
      - coefficient: -0.3381256474470346
        powers: {beta: 1, rudder: 4}
      - coefficient: -635.4365556039409
        powers: {alpha: 6, beta: 1, rudder: 4}
      - coefficient: 0.6294599310405354
        powers: {beta: 2, rudder: 3}
      - coefficient: 959.959814350252
        powers: {alpha: 6, beta: 2, rudder: 1}
      - coefficient: -71.28564256859
        powers: {alpha: 3, beta: 2, rudder: 1}
      - coefficient: -7.460405576459465
        powers: {alpha: 3, rudder: 3}
      - coefficient: 119.56530603319214
        powers: {alpha: 6, rudder: 3}
      - coefficient: -54.52671462007155
        powers: {alpha: 4, beta: 1, rudder: 2}
      - coefficient: 0.9018646020364651
        powers: {alpha: 1, beta: 2, rudder: 1}
      - coefficient: -1306.2425536059704
        powers: {alpha: 5, beta: 2, rudder: 1}
      - coefficient: 567.0348943762195
        powers: {alpha: 4, beta: 2, rudder: 1}
      - coefficient: 387.12706483148645
        powers: {alpha: 5, beta: 1, rudder: 4}
      - coefficient: -148.39332195961592
        powers: {alpha: 5, rudder: 3}
      - coefficient: 59.088457071046655
        powers: {alpha: 4, rudder: 3}
      - coefficient: -7.122433926291417
        powers: {alpha: 2, beta: 1, rudder: 4}
      - coefficient: 83.72792657688746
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
      - coefficient: -0.0028650256082253323
        powers: {}
      - coefficient: -157.24621193485459
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.3588331377089719
        powers: {alpha: 2, beta: 1}
      - coefficient: 0.0014850133994907691
        powers: {beta: 1}
      - coefficient: 193.42159919206557
        powers: {alpha: 5, beta: 1}
      - coefficient: -0.028243276976721434
        powers: {alpha: 2}
      - coefficient: -0.060698975271534054
        powers: {alpha: 1}
      - coefficient: 4.8700278596302535
        powers: {alpha: 3}
      - coefficient: -32.88554615361043
        powers: {alpha: 6}
      - coefficient: -25.304112929910527
        powers: {alpha: 4}
      - coefficient: 48.74297942172743
        powers: {alpha: 5}
      - coefficient: -74.3360720507663
        powers: {alpha: 4, beta: 1}
      - coefficient: 3422.055660002156
        powers: {alpha: 6, beta: 3}
      - coefficient: -0.039543822260876625
        powers: {alpha: 1, beta: 1}
      - coefficient: -4546.096856922521
        powers: {alpha: 5, beta: 3}
      - coefficient: 2.0095810490019606
        powers: {alpha: 1, beta: 3}
      - coefficient: -0.18620744155958147
        powers: {beta: 4}
      - coefficient: 593.1514927225641
        powers: {alpha: 6, beta: 2}
      - coefficient: -782.1888879581677
        powers: {alpha: 5, beta: 2}
      - coefficient: 0.5947752849877828
        powers: {alpha: 1, beta: 2}
      - coefficient: -63.49944966722927
        powers: {alpha: 3, beta: 2}
      - coefficient: 363.2099023047343
        powers: {alpha: 4, beta: 2}
      - coefficient: -366.57496596092204
        powers: {alpha: 6, beta: 4}
      - coefficient: 171.23206446216477
        powers: {alpha: 5, beta: 4}
      - coefficient: 0.04470016037447035
        powers: {beta: 3}
      - coefficient: 1960.6295411586295
        powers: {alpha: 4, beta: 3}
      - coefficient: -11.731640779303786
        powers: {alpha: 2, beta: 3}
      - coefficient: -258.3851299762163
        powers: {alpha: 3, beta: 3}
      - coefficient: 8.067159683550376
        powers: {alpha: 3, beta: 1}
      - coefficient: 0.6001429768655846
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
      - coefficient: 0.19826723509482033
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
      - coefficient: -0.009248182827574968
        powers: {}
      - coefficient: -19.34527131909502
        powers: {alpha: 6}
      - coefficient: -0.06280904360308912
        powers: {alpha: 1}
      - coefficient: 0.10069391070645438
        powers: {alpha: 2}
      - coefficient: 0.036847853214363575
        powers: {alpha: 1, beta: 1}
      - coefficient: 0.03367662246986979
        powers: {beta: 2}
      - coefficient: 0.00732303713276972
        powers: {beta: 1}
      - coefficient: -2359.488598646018
        powers: {alpha: 6, beta: 3}
      - coefficient: -12.689740456613935
        powers: {alpha: 4}
      - coefficient: 2684.799840864014
        powers: {alpha: 5, beta: 3}
      - coefficient: -0.26937016657686425
        powers: {beta: 4}
      - coefficient: -0.5219555071805054
        powers: {alpha: 1, beta: 3}
      - coefficient: 175.69616931934186
        powers: {alpha: 6, beta: 1}
      - coefficient: -208.03549768984996
        powers: {alpha: 5, beta: 1}
      - coefficient: 26.952659241147813
        powers: {alpha: 5}
      - coefficient: 2.093452374275019
        powers: {alpha: 3}
      - coefficient: 0.2563150687728151
        powers: {alpha: 1, beta: 2}
      - coefficient: -12.730752302035567
        powers: {alpha: 3, beta: 2}
      - coefficient: 93.08041213149083
        powers: {alpha: 4, beta: 2}
      - coefficient: -0.01618592476519092
        powers: {beta: 3}
      - coefficient: 17.023391286697112
        powers: {alpha: 4, beta: 4}
      - coefficient: -248.9114340966384
        powers: {alpha: 5, beta: 2}
      - coefficient: 4.4574207131756305
        powers: {alpha: 2, beta: 3}
      - coefficient: 82.0801628853325
        powers: {alpha: 4, beta: 1}
      - coefficient: -10.966130388202787
        powers: {alpha: 3, beta: 1}
      - coefficient: -962.9452257552085
        powers: {alpha: 4, beta: 3}
      - coefficient: 101.23300775808161
        powers: {alpha: 3, beta: 3}
      - coefficient: -0.1955152777194324
        powers: {alpha: 2, beta: 1}
      - coefficient: -1.797068180805644
        powers: {alpha: 1, beta: 4}
      - coefficient: 219.15203608304648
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
      - coefficient: 0.021629145365556178
        powers: {p_hat: 1}
      - coefficient: -0.1914582857371583
        powers: {alpha: 1, p_hat: 1}
      - coefficient: 0.5891409624650261
        powers: {alpha: 2, p_hat: 1}
      - coefficient: -3.802454201107006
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
      - coefficient: 0.028045010422757057
        powers: {}
      - coefficient: 0.052441627589880836
        powers: {beta: 1}
      - coefficient: -2.043539560457452
        powers: {alpha: 3, beta: 1}
      - coefficient: 0.1243545769687701
        powers: {alpha: 1}
      - coefficient: -0.4625746611177175
        powers: {beta: 2}
      - coefficient: -0.3112819190146021
        powers: {alpha: 2}
      - coefficient: 1.9856839274272622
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
      - coefficient: -0.001723700085642364
        powers: {}
      - coefficient: 0.022552984631884713
        powers: {alpha: 2}
      - coefficient: 11.860411909264071
        powers: {alpha: 6, beta: 1}
      - coefficient: -5.373768924085338
        powers: {alpha: 5, beta: 1}
      - coefficient: 0.004102650471759427
        powers: {beta: 1}
      - coefficient: -0.004479290398979603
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
      - coefficient: -0.0004041821377376992
        powers: {}
      - coefficient: 5.419658420132329
        powers: {alpha: 3}
      - coefficient: -0.061300940509698684
        powers: {alpha: 1}
      - coefficient: -17.0183729747504
        powers: {alpha: 4}
      - coefficient: 19.501499080694124
        powers: {alpha: 5}
      - coefficient: -0.3786342771174539
        powers: {alpha: 2}
      - coefficient: -0.15433550864341009
        powers: {beta: 2}
      - coefficient: -8.014183495152198
        powers: {alpha: 4, beta: 1}
      - coefficient: 0.00126367276362329
        powers: {beta: 1}
      - coefficient: 20.60497843001816
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.6616031244999014
        powers: {alpha: 2, beta: 1}
      - coefficient: 1.8085895536148218
        powers: {beta: 4}
      - coefficient: 266.42923382965824
        powers: {alpha: 4, beta: 3}
      - coefficient: -6.40535345008899
        powers: {alpha: 6}
      - coefficient: -0.015790628257020003
        powers: {beta: 3}
      - coefficient: 966.3318961480543
        powers: {alpha: 5, beta: 2}
      - coefficient: -16973.386737658013
        powers: {alpha: 5, beta: 4}
      - coefficient: -455.1064733493942
        powers: {alpha: 6, beta: 3}
      - coefficient: -0.007122768999620125
        powers: {alpha: 1, beta: 1}
      - coefficient: -3.480133320740049
        powers: {alpha: 2, beta: 3}
      - coefficient: 0.788074727029415
        powers: {alpha: 1, beta: 3}
      - coefficient: -70.52532251483758
        powers: {alpha: 3, beta: 3}
      - coefficient: 1.447827643608922
        powers: {alpha: 1, beta: 4}
      - coefficient: -990.4637508519731
        powers: {alpha: 6, beta: 2}
      - coefficient: -211.25430246563548
        powers: {alpha: 4, beta: 2}
      - coefficient: 10.686551850442704
        powers: {alpha: 2, beta: 2}
      - coefficient: -32.012822715367186
        powers: {alpha: 3, beta: 2}
      - coefficient: 16133.839978095373
        powers: {alpha: 6, beta: 4}
      - coefficient: 4867.831622391364
        powers: {alpha: 4, beta: 4}
      - coefficient: -116.75513875233484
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
      - coefficient: 0.28590774356047993
        powers: {alpha: 1, aileron: 2, beta: 1}
      - coefficient: 325.6868090823202
        powers: {alpha: 6, aileron: 2}
      - coefficient: -0.018008989607777706
        powers: {aileron: 2}
      - coefficient: 0.24102520645185974
        powers: {aileron: 4}
      - coefficient: -1033.661490119721
        powers: {alpha: 6, aileron: 4}
      - coefficient: -278.4241606252811
        powers: {alpha: 5, aileron: 2}
      - coefficient: -0.7048802565019386
        powers: {alpha: 1, aileron: 2}
      - coefficient: 44.24646344570916
        powers: {alpha: 4, aileron: 1}
      - coefficient: -6.944396672447847
        powers: {alpha: 2, aileron: 2}
      - coefficient: 1038.2236320111374
        powers: {alpha: 4, aileron: 4}
      - coefficient: 7.143040248740092
        powers: {alpha: 1, aileron: 4}
      - coefficient: -516.449590833692
        powers: {alpha: 3, aileron: 4}
      - coefficient: -0.13040033530002051
        powers: {aileron: 2, beta: 1}
      - coefficient: 1.1193506391683503
        powers: {aileron: 4, beta: 1}
      - coefficient: -1.950860420048923
        powers: {aileron: 4, beta: 2}
      - coefficient: 139.49471347543974
        powers: {alpha: 5, aileron: 2, beta: 2}
      - coefficient: -0.038968602009016924
        powers: {alpha: 1, aileron: 3}
      - coefficient: 0.014186543774445132
        powers: {alpha: 1, aileron: 1, beta: 1}
      - coefficient: 47.9663197696289
        powers: {alpha: 2, aileron: 4}
      - coefficient: 45.88755271224486
        powers: {alpha: 3, aileron: 2}
      - coefficient: 30.894846875235324
        powers: {alpha: 2, aileron: 2, beta: 2}
      - coefficient: -103.19136474945353
        powers: {alpha: 3, aileron: 2, beta: 2}
      - coefficient: -49.55657101325711
        powers: {alpha: 5, aileron: 2, beta: 1}
      - coefficient: -4.336825598527734
        powers: {alpha: 2, aileron: 2, beta: 1}
      - coefficient: 38.42381643605935
        powers: {alpha: 4, aileron: 2, beta: 1}
      - coefficient: -8.21038020860232
        powers: {alpha: 3, aileron: 1}
      - coefficient: 57.050874858509935
        powers: {alpha: 6, aileron: 1}
      - coefficient: -85.68933602238184
        powers: {alpha: 5, aileron: 1}
      - coefficient: 241.47321956139785
        powers: {alpha: 5, aileron: 4, beta: 2}
      - coefficient: 0.09867656291629459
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
      - coefficient: -0.05614974692983532
        powers: {alpha: 1}
      - coefficient: 0.08752522827910227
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
      - coefficient: -0.04550718702685364
        powers: {aileron: 2}
      - coefficient: 0.009923336722118358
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
      - coefficient: 0.3470879139807107
        powers: {alpha: 1}
      - coefficient: -0.4861420470544567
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
      - coefficient: -0.19742654998667233
        powers: {alpha: 1}
      - coefficient: -0.09749960849315639
        powers: {alpha: 2}
      - coefficient: -0.05849808925482092
        powers: {beta: 3}
      - coefficient: 0.0008165261453288108
        powers: {}
      - coefficient: 9.07940553818673
        powers: {alpha: 6}
      - coefficient: 4.661140150448476
        powers: {alpha: 3}
      - coefficient: 0.012488625644872674
        powers: {beta: 1}
      - coefficient: -0.9716798435307068
        powers: {alpha: 2, beta: 1}
      - coefficient: -10.822480275688653
        powers: {alpha: 4}
      - coefficient: -1241.543425556325
        powers: {alpha: 6, beta: 3}
      - coefficient: 0.08146712022391643
        powers: {alpha: 1, beta: 1}
      - coefficient: -1030.6657009526702
        powers: {alpha: 6, beta: 2}
      - coefficient: -323.5465236432125
        powers: {alpha: 4, beta: 2}
      - coefficient: 0.7006628201659927
        powers: {alpha: 1, beta: 2}
      - coefficient: -557.1892419954137
        powers: {alpha: 3, beta: 4}
      - coefficient: -407.5263433294005
        powers: {alpha: 4, beta: 3}
      - coefficient: -2.9870389721591732
        powers: {alpha: 3, beta: 1}
      - coefficient: 17257.37817456596
        powers: {alpha: 6, beta: 4}
      - coefficient: 7224.163550247167
        powers: {alpha: 4, beta: 4}
      - coefficient: 1.6047248315253864
        powers: {alpha: 5}
      - coefficient: 10.307394656370608
        powers: {alpha: 2, beta: 3}
      - coefficient: 45.49911563620471
        powers: {alpha: 4, beta: 1}
      - coefficient: 109.75765248435674
        powers: {alpha: 6, beta: 1}
      - coefficient: -128.26457484344664
        powers: {alpha: 5, beta: 1}
      - coefficient: -20353.739243533808
        powers: {alpha: 5, beta: 4}
      - coefficient: 1122.0413954737326
        powers: {alpha: 5, beta: 2}
      - coefficient: 4.185837521157871
        powers: {alpha: 2, beta: 2}
      - coefficient: -67.461447395498
        powers: {alpha: 2, beta: 4}
      - coefficient: -0.010074925321677091
        powers: {beta: 2}
      - coefficient: 1362.6911602331202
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
      - coefficient: 0.10093371583334462
        powers: {p_hat: 1}
      - coefficient: 0.3361150787713065
        powers: {alpha: 1, p_hat: 1}
      - coefficient: -26.304004634775712
        powers: {alpha: 3, p_hat: 1}
      - coefficient: -5.29370723414534
        powers: {alpha: 2, p_hat: 1}
      - coefficient: 287.51714473406173
        powers: {alpha: 4, p_hat: 1}
      - coefficient: 545.3984185177028
        powers: {alpha: 6, p_hat: 1}
      - coefficient: -707.6162263465898
        powers: {alpha: 5, p_hat: 1}
      - coefficient: -127.48431850844739
        powers: {alpha: 6, p_hat: 2}
      - coefficient: 141.20326228583787
        powers: {alpha: 5, p_hat: 2}
      - coefficient: -50.723105538479174
        powers: {alpha: 4, p_hat: 2}
      - coefficient: 0.2555537574309736
        powers: {alpha: 2, p_hat: 2}
      - coefficient: -0.0002062041899398625
        powers: {p_hat: 2}
      - coefficient: -0.04415268508929142
        powers: {alpha: 1, p_hat: 2}
      - coefficient: 5.529240713705147
        powers: {alpha: 3, p_hat: 2}
      - coefficient: 106228.31153573519
        powers: {alpha: 6, p_hat: 6}
      - coefficient: -518.8928252294791
        powers: {alpha: 4, p_hat: 4}
      - coefficient: -0.45167801161133536
        powers: {alpha: 1, p_hat: 4}
      - coefficient: -117659.83694258836
        powers: {alpha: 5, p_hat: 6}
      - coefficient: 1444.496723830853
        powers: {alpha: 5, p_hat: 4}
      - coefficient: 36.79091849790202
        powers: {alpha: 1, p_hat: 6}
      - coefficient: 2.6142920555985856
        powers: {alpha: 2, p_hat: 4}
      - coefficient: -212.94418434610054
        powers: {alpha: 2, p_hat: 6}
      - coefficient: 56.56363699177323
        powers: {alpha: 3, p_hat: 4}
      - coefficient: -4607.326691001236
        powers: {alpha: 3, p_hat: 6}
      - coefficient: -1304.1531588289104
        powers: {alpha: 6, p_hat: 4}
      - coefficient: 42265.82463979975
        powers: {alpha: 4, p_hat: 6}
      - coefficient: 0.17182288403387017
        powers: {p_hat: 6}
      - coefficient: -0.0021094504363364055
        powers: {p_hat: 4}
      - coefficient: -1.5348453483508338e-08
        powers: {alpha: 6, p_hat: 7}
      - coefficient: 1.9574276008712438e-11
        powers: {alpha: 5, p_hat: 5}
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
      - coefficient: 4.520931801159127
        powers: {alpha: 6, aileron: 3}
      - coefficient: -0.07454555466104977
        powers: {aileron: 4}
      - coefficient: -0.928318694548351
        powers: {alpha: 2, aileron: 3}
      - coefficient: 0.03588131773137461
        powers: {aileron: 2}
      - coefficient: -8.442653712780917
        powers: {alpha: 5, aileron: 1}
      - coefficient: -0.559809004612465
        powers: {alpha: 2, aileron: 1}
      - coefficient: 6.163597286214109
        powers: {alpha: 4, aileron: 1}
      - coefficient: -26.22689352131182
        powers: {alpha: 6, aileron: 4}
      - coefficient: -0.04058017304790807
        powers: {aileron: 2, beta: 1}
      - coefficient: -0.026525301804334333
        powers: {aileron: 1, beta: 1}
      - coefficient: 0.08524344075959898
        powers: {alpha: 1, aileron: 1, beta: 1}
      - coefficient: -0.4592382857084262
        powers: {alpha: 2, aileron: 1, beta: 2}
      - coefficient: 2.0876895852285764
        powers: {alpha: 3, aileron: 2, beta: 2}
      - coefficient: -1.2349426116852082
        powers: {alpha: 2, aileron: 2}
      - coefficient: 2.0402007950000867
        powers: {alpha: 3, aileron: 2}
      - coefficient: 2.245011394593594
        powers: {alpha: 2, aileron: 4}
      - coefficient: -100.19038833330397
        powers: {alpha: 5, aileron: 3, beta: 3}
      - coefficient: 0.45450483558512833
        powers: {alpha: 1, aileron: 3}
      - coefficient: -0.04590084147020202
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
      - coefficient: 0.2839300421690256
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
      - coefficient: -0.0661254329778841
        powers: {aileron: 1}
      - coefficient: 0.5062019586999624
        powers: {aileron: 2}
      - coefficient: -3.67557234172614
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
      - coefficient: 2.1113453362868593
        powers: {alpha: 6}
      - coefficient: -0.5770905055902977
        powers: {alpha: 3, beta: 2}
      - coefficient: -0.8090633885866199
        powers: {alpha: 2, beta: 3}
      - coefficient: -1.7757202978266031
        powers: {alpha: 4}
      - coefficient: -0.020900826410448835
        powers: {alpha: 1}
      - coefficient: 0.7206730980457146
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
      - coefficient: -0.0003428891986511759
        powers: {}
      - coefficient: -7.9826092112820906
        powers: {alpha: 3}
      - coefficient: 0.053437507459323776
        powers: {alpha: 1}
      - coefficient: 87.95915615665494
        powers: {alpha: 4}
      - coefficient: -1.091593410640603
        powers: {alpha: 2}
      - coefficient: 185.298424967076
        powers: {alpha: 6}
      - coefficient: -228.9926445857424
        powers: {alpha: 5}
      - coefficient: -0.28862428378895266
        powers: {beta: 2}
      - coefficient: 3.6883045250669992
        powers: {beta: 4}
      - coefficient: -6841.833029361869
        powers: {alpha: 4, beta: 2}
      - coefficient: -4.794701416127753
        powers: {alpha: 1, beta: 2}
      - coefficient: 17406.747065398184
        powers: {alpha: 5, beta: 2}
      - coefficient: 88754.11511575688
        powers: {alpha: 4, beta: 4}
      - coefficient: 62.475607213693905
        powers: {alpha: 1, beta: 4}
      - coefficient: 179950.76863785664
        powers: {alpha: 6, beta: 4}
      - coefficient: 78.69021745475153
        powers: {alpha: 2, beta: 2}
      - coefficient: -13921.74404349071
        powers: {alpha: 6, beta: 2}
      - coefficient: 675.5018448348758
        powers: {alpha: 3, beta: 2}
      - coefficient: -225272.71883363227
        powers: {alpha: 5, beta: 4}
      - coefficient: -1006.0664037965971
        powers: {alpha: 2, beta: 4}
      - coefficient: -8845.31683502561
        powers: {alpha: 3, beta: 4}
      - coefficient: 0.002871394561099966
        powers: {beta: 1}
      - coefficient: 0.19234174906594492
        powers: {alpha: 2, beta: 1}
      - coefficient: -0.02917741618451997
        powers: {beta: 3}
      - coefficient: -45.79746968883521
        powers: {alpha: 6, beta: 1}
      - coefficient: 2.774701082533456
        powers: {alpha: 3, beta: 1}
      - coefficient: 58.16280287462977
        powers: {alpha: 5, beta: 1}
      - coefficient: -23.76409476656154
        powers: {alpha: 4, beta: 1}
      - coefficient: -0.028304212506791188
        powers: {alpha: 1, beta: 1}
      - coefficient: -0.03238676031671591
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
      - coefficient: 352818.9796341584
        powers: {alpha: 6, q_hat: 2}
      - coefficient: -508132.1028763753
        powers: {alpha: 5, q_hat: 2}
      - coefficient: 2061.3396382650626
        powers: {alpha: 6, q_hat: 1}
      - coefficient: 260.9474142031702
        powers: {alpha: 1, q_hat: 2}
      - coefficient: 1102.75748500228
        powers: {alpha: 4, q_hat: 1}
      - coefficient: 249032.50789087793
        powers: {alpha: 4, q_hat: 2}
      - coefficient: -13.844228157088406
        powers: {alpha: 2, q_hat: 1}
      - coefficient: -2690.6712108986494
        powers: {alpha: 5, q_hat: 1}
      - coefficient: -108.80156690282826
        powers: {alpha: 3, q_hat: 1}
      - coefficient: -42760.97014136585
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
      - coefficient: 0.013844711285175686
        powers: {elevator: 2}
      - coefficient: -0.05108733806939034
        powers: {alpha: 1, elevator: 2}
      - coefficient: -5.078127819891627
        powers: {alpha: 2, elevator: 4}
      - coefficient: -0.11810378601423131
        powers: {alpha: 1, elevator: 1}
      - coefficient: -0.2614406299077944
        powers: {alpha: 2, elevator: 3}
      - coefficient: 0.007788839077378445
        powers: {elevator: 1}
      - coefficient: -0.2646453057201435
        powers: {alpha: 2, elevator: 1}
      - coefficient: 0.37489238977647366
        powers: {alpha: 1, elevator: 3}
      - coefficient: 0.1529662381866838
        powers: {elevator: 4}
      - coefficient: 0.06333021865876841
        powers: {beta: 1, elevator: 2}
      - coefficient: 0.22355182352315184
        powers: {alpha: 1, beta: 2, elevator: 1}
      - coefficient: 31.131522107656362
        powers: {alpha: 6, elevator: 1}
      - coefficient: 0.45394448758111233
        powers: {alpha: 1, beta: 1, elevator: 4}
      - coefficient: -68.57813694535685
        powers: {alpha: 6, elevator: 4}
      - coefficient: 0.30901233323794475
        powers: {alpha: 1, elevator: 4}
      - coefficient: 97.3950356265245
        powers: {alpha: 6, elevator: 2}
      - coefficient: 0.43804149959181804
        powers: {alpha: 2, elevator: 2}
      - coefficient: 0.006946300793788381
        powers: {beta: 1, elevator: 1}
      - coefficient: -92.98394201474837
        powers: {alpha: 5, elevator: 2}
      - coefficient: 34.13105542470978
        powers: {alpha: 4, elevator: 4}
      - coefficient: -38.3182004144849
        powers: {alpha: 5, elevator: 1}
      - coefficient: -0.14653795613386503
        powers: {alpha: 2, beta: 1, elevator: 2}
      - coefficient: -0.34601576250053123
        powers: {beta: 1, elevator: 4}
      - coefficient: -0.08017091044544779
        powers: {beta: 1, elevator: 3}
      - coefficient: 0.013457905817994286
        powers: {elevator: 3}
      - coefficient: -4.235250302746537
        powers: {alpha: 4, beta: 2, elevator: 2}
      - coefficient: -3.0793067679001243
        powers: {alpha: 2, beta: 2, elevator: 3}
      - coefficient: 13.057965864314935
        powers: {alpha: 4, elevator: 1}
      - coefficient: 21.33245381933186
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
      - coefficient: -5.9159232039336676
        powers: {alpha: 6, beta: 1}
      - coefficient: 12.660945881462844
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
      - coefficient: 0.17699797379331503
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
      - coefficient: -0.509942848157307
        powers: {alpha: 4}
      - coefficient: -2.5740156636908025
        powers: {alpha: 6, beta: 1}
      - coefficient: -5.089721762430678
        powers: {alpha: 5, beta: 2}
      - coefficient: -2.456964547071165
        powers: {alpha: 6}
      - coefficient: 2.1501320345441526
        powers: {alpha: 5}
      - coefficient: 0.955865916403278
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
      - coefficient: -11.63798634569322
        powers: {alpha: 5}
      - coefficient: -0.04105092783904931
        powers: {}
      - coefficient: 7.161235711030746
        powers: {alpha: 4}
      - coefficient: 0.1303575346630042
        powers: {alpha: 1}
      - coefficient: 0.08263790556676595
        powers: {beta: 1}
      - coefficient: -0.5851289339958661
        powers: {alpha: 2, beta: 1}
      - coefficient: 0.17600044476412957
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
      - coefficient: 0.9444004017151519
        powers: {elevator: 1}
      - coefficient: -0.6708438265995442
        powers: {elevator: 3}
      - coefficient: -0.5005378488842492
        powers: {beta: 2, elevator: 1}
      - coefficient: 0.6674336630971623
        powers: {elevator: 4}
      - coefficient: -1.5511886178069945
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
      - coefficient: 0.02797989003041054
        powers: {alpha: 3}
      - coefficient: -2.0809717903615046
        powers: {alpha: 4, beta: 2}
      - coefficient: 26.272847962300304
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
      - coefficient: -0.0023090707092634395
        powers: {}
      - coefficient: 2.2056117580373464
        powers: {alpha: 3}
      - coefficient: 14.403791506182936
        powers: {alpha: 3, beta: 1}
      - coefficient: -0.15538837677616596
        powers: {beta: 2}
      - coefficient: 0.4087094768243787
        powers: {alpha: 1, beta: 2}
      - coefficient: 1.5371666395406964
        powers: {beta: 4}
      - coefficient: -3.469517050992442
        powers: {alpha: 1, beta: 4}
      - coefficient: -16.440471968189495
        powers: {alpha: 6}
      - coefficient: 0.003069232985147899
        powers: {alpha: 1}
      - coefficient: -0.15760621135625733
        powers: {alpha: 2}
      - coefficient: 1.7292488965498276
        powers: {alpha: 2, beta: 2}
      - coefficient: -155.23691339935513
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.47326830146341387
        powers: {alpha: 2, beta: 1}
      - coefficient: 1.77543049344136
        powers: {alpha: 1, beta: 3}
      - coefficient: 432.8254596985885
        powers: {alpha: 6, beta: 2}
      - coefficient: -221.94577774543032
        powers: {alpha: 3, beta: 3}
      - coefficient: -11.383573293607068
        powers: {alpha: 4}
      - coefficient: 23.217455419385583
        powers: {alpha: 5}
      - coefficient: 2189.1959854139864
        powers: {alpha: 6, beta: 3}
      - coefficient: -4.223343409471699
        powers: {alpha: 2, beta: 3}
      - coefficient: -0.1461357663173967
        powers: {alpha: 1, beta: 1}
      - coefficient: 216.31595368430297
        powers: {alpha: 5, beta: 1}
      - coefficient: -99.2034238567824
        powers: {alpha: 4, beta: 1}
      - coefficient: 0.003957252661414596
        powers: {beta: 1}
      - coefficient: -0.07649320774086049
        powers: {beta: 3}
      - coefficient: 280.03380955131126
        powers: {alpha: 4, beta: 2}
      - coefficient: -597.9279695236387
        powers: {alpha: 5, beta: 2}
      - coefficient: -48.207841493919084
        powers: {alpha: 3, beta: 2}
      - coefficient: 1437.2364123111172
        powers: {alpha: 4, beta: 3}
      - coefficient: -3076.7288635837363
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
      - coefficient: 0.11171387915046685
        powers: {q_hat: 1}
      - coefficient: 890.2821154870142
        powers: {alpha: 1, q_hat: 2}
      - coefficient: 11089.26971542803
        powers: {alpha: 6, q_hat: 1}
      - coefficient: 1.4257656523062194
        powers: {alpha: 1, q_hat: 1}
      - coefficient: 5162.637924361248
        powers: {alpha: 4, q_hat: 1}
      - coefficient: -121410.90063154687
        powers: {alpha: 3, q_hat: 2}
      - coefficient: -74.74453630536573
        powers: {alpha: 2, q_hat: 1}
      - coefficient: -13625.130118653244
        powers: {alpha: 5, q_hat: 1}
      - coefficient: -418.90807947791757
        powers: {alpha: 3, q_hat: 1}
      - coefficient: -3498.0632457627016
        powers: {alpha: 2, q_hat: 2}
      - coefficient: 1351664.552502364
        powers: {alpha: 6, q_hat: 2}
      - coefficient: 823267.0688513147
        powers: {alpha: 4, q_hat: 2}
      - coefficient: -1824881.5578023554
        powers: {alpha: 5, q_hat: 2}
      - coefficient: 427078.0974161337
        powers: {alpha: 2, q_hat: 3}
      - coefficient: -7435098.183903718
        powers: {alpha: 4, q_hat: 3}
      - coefficient: -752.6071335330595
        powers: {q_hat: 3}
      - coefficient: -54451753.79848931
        powers: {alpha: 6, q_hat: 3}
      - coefficient: 48713739.67638956
        powers: {alpha: 5, q_hat: 3}
      - coefficient: 23083324654.492542
        powers: {alpha: 1, q_hat: 6}
      - coefficient: 2544540659.5296073
        powers: {alpha: 6, q_hat: 5}
      - coefficient: 51310.20518565155
        powers: {alpha: 1, q_hat: 3}
      - coefficient: -2650804.8055553264
        powers: {alpha: 3, q_hat: 3}
      - coefficient: -65185.16211955263
        powers: {q_hat: 4}
      - coefficient: 537210503630.1056
        powers: {alpha: 2, q_hat: 6}
      - coefficient: -1662093693812.6455
        powers: {alpha: 3, q_hat: 6}
      - coefficient: -74949520812278.58
        powers: {alpha: 6, q_hat: 6}
      - coefficient: 72468461636807.34
        powers: {alpha: 5, q_hat: 6}
      - coefficient: -722128117.3659146
        powers: {alpha: 1, q_hat: 5}
      - coefficient: 6519189365608.0625
        powers: {alpha: 1, q_hat: 7}
      - coefficient: -16446425665125.71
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
      - coefficient: 0.013844711285175686
        powers: {elevator: 2}
      - coefficient: -0.05108733806939034
        powers: {alpha: 1, elevator: 2}
      - coefficient: -5.078127819891627
        powers: {alpha: 2, elevator: 4}
      - coefficient: -0.11810378601423131
        powers: {alpha: 1, elevator: 1}
      - coefficient: -0.2614406299077944
        powers: {alpha: 2, elevator: 3}
      - coefficient: 0.007788839077378445
        powers: {elevator: 1}
      - coefficient: -0.2646453057201435
        powers: {alpha: 2, elevator: 1}
      - coefficient: 0.37489238977647366
        powers: {alpha: 1, elevator: 3}
      - coefficient: 0.1529662381866838
        powers: {elevator: 4}
      - coefficient: 0.06333021865876841
        powers: {beta: 1, elevator: 2}
      - coefficient: 0.22355182352315184
        powers: {alpha: 1, beta: 2, elevator: 1}
      - coefficient: 31.131522107656362
        powers: {alpha: 6, elevator: 1}
      - coefficient: 0.45394448758111233
        powers: {alpha: 1, beta: 1, elevator: 4}
      - coefficient: -68.57813694535685
        powers: {alpha: 6, elevator: 4}
      - coefficient: 0.30901233323794475
        powers: {alpha: 1, elevator: 4}
      - coefficient: 97.3950356265245
        powers: {alpha: 6, elevator: 2}
      - coefficient: 0.43804149959181804
        powers: {alpha: 2, elevator: 2}
      - coefficient: 0.006946300793788381
        powers: {beta: 1, elevator: 1}
      - coefficient: -92.98394201474837
        powers: {alpha: 5, elevator: 2}
      - coefficient: 34.13105542470978
        powers: {alpha: 4, elevator: 4}
      - coefficient: -38.3182004144849
        powers: {alpha: 5, elevator: 1}
      - coefficient: -0.14653795613386503
        powers: {alpha: 2, beta: 1, elevator: 2}
      - coefficient: -0.34601576250053123
        powers: {beta: 1, elevator: 4}
      - coefficient: -0.08017091044544779
        powers: {beta: 1, elevator: 3}
      - coefficient: 0.013457905817994286
        powers: {elevator: 3}
      - coefficient: -4.235250302746537
        powers: {alpha: 4, beta: 2, elevator: 2}
      - coefficient: -3.0793067679001243
        powers: {alpha: 2, beta: 2, elevator: 3}
      - coefficient: 13.057965864314935
        powers: {alpha: 4, elevator: 1}
      - coefficient: 21.33245381933186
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
      - coefficient: 0.021182005892501438
        powers: {alpha: 1}
      - coefficient: -0.0043974603528430046
        powers: {}
      - coefficient: 0.33988754304501523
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
      - coefficient: 0.17699797379331503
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
      - coefficient: -0.01846158071301827
        powers: {alpha: 1}
      - coefficient: 0.0003738890896734545
        powers: {}
      - coefficient: 5.832980122113602
        powers: {alpha: 3, beta: 2}
      - coefficient: -12.56581614206646
        powers: {alpha: 3, beta: 4}
      - coefficient: 0.04928208054587084
        powers: {alpha: 2}
      - coefficient: -2.508247932927275
        powers: {alpha: 6, beta: 1}
      - coefficient: 0.1134321073554676
        powers: {alpha: 2, beta: 1}
      - coefficient: 1.1938966532339153
        powers: {alpha: 5}
      - coefficient: -0.7870820146417161
        powers: {alpha: 4}
      - coefficient: 0.020613850192043256
        powers: {beta: 2}
      - coefficient: 31.901831166716043
        powers: {alpha: 6, beta: 3}
      - coefficient: -1.4182803494181162
        powers: {alpha: 2, beta: 3}
      - coefficient: -1.6662591016741708
        powers: {alpha: 2, beta: 2}
      - coefficient: -12.634082137604384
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
      - coefficient: -2.2548656071895716
        powers: {alpha: 2}
      - coefficient: -0.15325251426930095
        powers: {}
      - coefficient: 1.3934789574849116
        powers: {alpha: 1}
      - coefficient: 494.64160026791694
        powers: {alpha: 6}
      - coefficient: 2.4478352543659123
        powers: {beta: 3}
      - coefficient: -0.9830677864866434
        powers: {alpha: 1, beta: 1}
      - coefficient: 0.2689284708617336
        powers: {beta: 1}
      - coefficient: -30.539924750765497
        powers: {alpha: 3}
      - coefficient: 0.4360120137119022
        powers: {beta: 2}
      - coefficient: 630.1093482417818
        powers: {alpha: 3, beta: 2}
      - coefficient: -1469.278838199112
        powers: {alpha: 6, beta: 1}
      - coefficient: -652.0404275928577
        powers: {alpha: 5}
      - coefficient: 271.0341666041902
        powers: {alpha: 4}
      - coefficient: -11058.596003153809
        powers: {alpha: 6, beta: 2}
      - coefficient: 85.36770745070048
        powers: {alpha: 2, beta: 2}
      - coefficient: 6.218753866218673
        powers: {alpha: 2, beta: 1}
      - coefficient: 1511.8531493582034
        powers: {alpha: 5, beta: 1}
      - coefficient: -227.63336912658656
        powers: {alpha: 2, beta: 4}
      - coefficient: 14478.432595100925
        powers: {alpha: 5, beta: 2}
      - coefficient: 24365.075715657047
        powers: {alpha: 6, beta: 3}
      - coefficient: -8.891380345484151
        powers: {alpha: 1, beta: 2}
      - coefficient: -6024.365756086116
        powers: {alpha: 4, beta: 2}
      - coefficient: -28660.681142773454
        powers: {alpha: 5, beta: 3}
      - coefficient: 10699.315204830064
        powers: {alpha: 4, beta: 3}
      - coefficient: -117.07565543486376
        powers: {alpha: 2, beta: 3}
      - coefficient: -413.3759677789668
        powers: {alpha: 4, beta: 1}
      - coefficient: 14.757450447067306
        powers: {alpha: 1, beta: 3}
      - coefficient: -1048.642777222706
        powers: {alpha: 3, beta: 3}
      - coefficient: 3.265009610561945
        powers: {beta: 4}
      - coefficient: 461.2472152225222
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
      - coefficient: 25.053070535605126
        powers: {q_hat: 1}
      - coefficient: 24724894.24495911
        powers: {alpha: 1, q_hat: 4}
      - coefficient: -242047527.2911535
        powers: {alpha: 4, q_hat: 4}
      - coefficient: -8237792.230673814
        powers: {alpha: 6, q_hat: 2}
      - coefficient: 30196.215623931563
        powers: {alpha: 2, q_hat: 2}
      - coefficient: 8588794.856537545
        powers: {alpha: 5, q_hat: 2}
      - coefficient: -2349847.6652102973
        powers: {alpha: 4, q_hat: 2}
      - coefficient: -172.47552971671627
        powers: {alpha: 2, q_hat: 1}
      - coefficient: 26149.025091401712
        powers: {alpha: 6, q_hat: 1}
      - coefficient: -1348.6091321555348
        powers: {alpha: 3, q_hat: 1}
      - coefficient: -34044.14210571277
        powers: {alpha: 5, q_hat: 1}
      - coefficient: 13757.919159454612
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
      - coefficient: 0.9444004017151519
        powers: {elevator: 1}
      - coefficient: -0.6708438265995442
        powers: {elevator: 3}
      - coefficient: -0.5005378488842492
        powers: {beta: 2, elevator: 1}
      - coefficient: 0.6674336630971623
        powers: {elevator: 4}
      - coefficient: -1.5511886178069945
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
      - coefficient: -0.007993824616610403
        powers: {alpha: 1}
      - coefficient: 0.0015980767704737806
        powers: {}
      - coefficient: 0.14659437543239637
        powers: {alpha: 4}
      - coefficient: -0.1723408491589487
        powers: {beta: 3}
      - coefficient: -0.0211952032762597
        powers: {beta: 2}
      - coefficient: 0.013588332220947855
        powers: {alpha: 1, beta: 1}
      - coefficient: -0.040463143000074184
        powers: {alpha: 2}
      validity:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      saturation:
        alpha: [-0.08726646259971647, 0.5235987755982988]
        beta: [-0.2617993877991494, 0.2617993877991494]
      scale: 1.0
      hold: rational
