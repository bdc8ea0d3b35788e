# The case of the closed-loop Monte Carlo sweep (benchmarks/scenarios.py, upsetlab sweep): the
# GTM level at 100 ft/s and 1000 ft, the aileron sticks at t = 2 s at +5 deg (varied by the
# sweep: failure.time, failure.position), the regulator engages 1 s later (timeline.1.at).
# The regulator holds V, gamma and psi_dot and is scheduled on the stuck position (one design
# for every case), with noisy sensors (the noise follows the case's seed).
schema: upsetlab.scenario/1
name: gtm-aileron-sweep
aircraft: {model: gtm}
initial:
  trim: {V: 100, altitude: 1000}
controller:
  regulate: {V: 100, gamma: 0, psi_dot: 0}
  schedule: {aileron.position: [-8deg, -6deg, -4deg, -2deg, 0deg, 2deg, 4deg, 6deg, 8deg]}
  altitude: 1000
sensors:
  noise: {phi: 0.1deg, theta: 0.1deg, p: 0.2deg/s, q: 0.2deg/s, r: 0.2deg/s, u: 0.2}
timeline:
  - {at: 2.0, stuck: {aileron: 5deg}}
  - {at: 3.0, engage: {}}
end: {duration: 30, dt: 0.01}
metrics:
  recovery: {bank: 10deg, hold: 2}
  pass: {max_altitude_loss: 300, max_time_to_recover: 20}
