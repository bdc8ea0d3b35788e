# High bank at low speed recovered by the regulator: 60 deg of bank at 80 ft/s and 3000 ft
# (airspeed and angle of attack of the level trim kept). At t = 0.5 s the regulator of the
# normal aircraft (V, gamma, psi_dot, beta with all four effectors, scheduled in V) is
# engaged to roll the wings level and hold 80 ft/s.
schema: upsetlab.scenario/1
name: gtm-high-bank-low-speed-regulated
aircraft: {model: gtm}
initial:
  trim: {V: 80, altitude: 3000}
  upset: high-bank
controller:
  regulate: {V: trim, gamma: 0, psi_dot: 0, beta: 0}
  schedule: {V: "70:130:7"}
timeline:
  - {at: 0.5, engage: {}}
end: {duration: 30, dt: 0.01}
metrics:
  t_start: 0.0
  recovery: {bank: 10deg, rate: 5deg/s, gamma_min: -5deg, hold: 3}
  pass: {max_altitude_loss: 500, max_time_to_recover: 20}
