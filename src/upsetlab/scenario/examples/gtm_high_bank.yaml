# High bank at low speed: 60 deg of bank at 80 ft/s; the pilot rolls back with the aileron.
schema: upsetlab.scenario/1
name: gtm-high-bank-low-speed
aircraft: {model: gtm}
initial:
  trim: {V: 80, altitude: 3000}
  upset: high-bank
timeline:
  - {at: 0.2, command: {aileron: {step: -4deg}}}
  - {at: 2.0, command: {aileron: {value: 0.0}}}
end: {duration: 20, dt: 0.01}
metrics:
  t_start: 0.0
