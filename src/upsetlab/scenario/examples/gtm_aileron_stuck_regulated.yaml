# GTM in level flight at 100 ft/s and 1000 ft; the aileron sticks at +5 deg at t = 2 s. At
# t = 3 s the regulator of upsetlab.control (LQ with integral action, scheduled in V) is
# designed for the stuck aileron and engaged: it holds V, gamma and psi_dot with thrust,
# elevator and rudder, and the aircraft settles to the impaired trim (bank -2.2 deg,
# sideslip -3.0 deg, rudder -3.5 deg at 100 ft/s). Default design weights: the
# back-calculation anti-windup works on the command the rate-limited rudder can follow, so
# the rate-saturated rudder after the 1 s roll-off (bank -29 deg) does not wind the
# integrators up (with position-only back-calculation this run falls into a limit cycle;
# docs/scenarios.md).
schema: upsetlab.scenario/1
name: gtm-aileron-stuck-regulated
aircraft: {model: gtm}
initial:
  trim: {V: 100, altitude: 1000}
controller:
  regulate: {V: 100, gamma: 0, psi_dot: 0}
  schedule: {V: "90:120:7"}
timeline:
  - {at: 2.0, stuck: {aileron: 5deg}}
  - {at: 3.0, engage: {}}
end: {duration: 33, dt: 0.01}
metrics:
  recovery: {bank: 5deg, hold: 2}
  pass: {max_altitude_loss: 300, max_time_to_recover: 20}
