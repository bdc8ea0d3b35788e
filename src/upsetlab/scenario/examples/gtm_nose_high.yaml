# Nose-high upset: the GTM trimmed at 100 ft/s and 3000 ft, pitched up to 40 deg with its
# airspeed and angle of attack kept. Open-loop pilot inputs: push (elevator +5 deg, trailing
# edge down) for 2.5 s, then back to the trim position, and full thrust.
schema: upsetlab.scenario/1
name: gtm-nose-high
aircraft: {model: gtm}
initial:
  trim: {V: 100, altitude: 3000}
  upset: nose-high
timeline:
  - {at: 0.5, command: {elevator: {step: 5deg}}}
  - {at: 3.0, command: {elevator: {step: -5deg}}}
  - {at: 0.5, command: {thrust: {ramp: {to: 30, duration: 2}}}}
end: {duration: 30, dt: 0.01}
metrics:
  t_start: 0.0
  pass: {max_altitude_loss: 1000, max_time_to_recover: 25}
