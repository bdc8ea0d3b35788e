# GTM in level flight at 100 ft/s and 1000 ft; the aileron sticks at +5 deg at t = 2 s and
# nothing holds the aircraft (open loop): it rolls off, dives and reaches the ground.
schema: upsetlab.scenario/1
name: gtm-aileron-stuck-open-loop
aircraft: {model: gtm}
initial:
  trim: {V: 100, altitude: 1000}
timeline:
  - {at: 2.0, stuck: {aileron: 5deg}}
end: {duration: 60, dt: 0.01}
metrics:
  pass: {max_altitude_loss: 500}
