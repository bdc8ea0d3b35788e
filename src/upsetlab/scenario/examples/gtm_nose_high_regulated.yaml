# Nose-high upset recovered by the regulator: the GTM trimmed at 100 ft/s and 3000 ft,
# pitched up to 40 deg (airspeed and angle of attack kept: a 30 deg climb at once). At
# t = 0.5 s the regulator of upsetlab.control (normal aircraft: V, gamma, psi_dot, beta with
# thrust, elevator, aileron and rudder, scheduled in V) is engaged to bring the aircraft
# back to level flight at 100 ft/s.
schema: upsetlab.scenario/1
name: gtm-nose-high-regulated
aircraft: {model: gtm}
initial:
  trim: {V: 100, altitude: 3000}
  upset: nose-high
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
