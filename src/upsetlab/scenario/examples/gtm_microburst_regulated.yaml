# The microburst of gtm_microburst.yaml (GTM level at 100 ft/s and 300 ft, Oseguera-Bowles
# burst of peak outflow 15 ft/s, radius 600 ft, centred 1500 ft ahead; light Dryden
# turbulence, seed 1; 5 ft/s from the west) with the regulator of upsetlab.control engaged
# from t = 0: LQ with integral action holding the airspeed V (air-relative), the flight-path
# angle gamma (over the ground) and psi_dot with thrust, elevator and aileron, scheduled in V.
# Open loop the shipped gtm reaches the ground at t = 22.1 s (gtm-tables at t = 21.7 s);
# regulated it loses 12.9 ft (lowest at 15.6 s; gtm-tables 12.7 ft), the airspeed stays
# within 97.8-103.1 ft/s and the thrust is at its limits for 3.0 s
# (docs/scenarios.md).
schema: upsetlab.scenario/1
name: gtm-microburst-regulated
aircraft: {model: gtm}
initial:
  trim: {V: 100, altitude: 300}
controller:
  regulate: {V: 100, gamma: 0, psi_dot: 0}
  schedule: {V: "80:120:9"}
  free: [thrust, elevator, aileron]
disturbances:
  wind:
    - {kind: microburst, x_c: 1500, y_c: 0, radius: 600, z_m: 200, max_outflow: 15 ft/s}
    - {kind: steady, speed: 5 ft/s, direction: 270deg}
  turbulence: {severity: light}
timeline:
  - {at: 0.0, engage: {}}
end: {duration: 30, dt: 0.01}
metrics:
  pass: {max_altitude_loss: 50}
seed: 1
