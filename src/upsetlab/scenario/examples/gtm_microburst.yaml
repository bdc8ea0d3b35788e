# GTM in level flight at 100 ft/s and 300 ft flies into a microburst (Oseguera-Bowles, peak
# outflow 15 ft/s, radius 600 ft, centred 1500 ft ahead) in light Dryden turbulence, with a
# 5 ft/s wind from the west. Open loop: the growing headwind first raises the airspeed, the
# downdraft and the tailwind then take it away (down to 82 ft/s at 15.7 s) and the aircraft
# dives: the shipped gtm reaches the ground at t = 22.1 s (seed 1), its source tables (model
# gtm-tables) at t = 21.7 s (docs/scenarios.md). At a peak outflow of 20 ft/s both reach
# it sooner (gtm 20.9 s, gtm-tables 20.7 s).
schema: upsetlab.scenario/1
name: gtm-microburst-open-loop
aircraft: {model: gtm}
initial:
  trim: {V: 100, altitude: 300}
disturbances:
  wind:
    - {kind: microburst, x_c: 1500, y_c: 0, radius: 600, z_m: 200, max_outflow: 15 ft/s}
    - {kind: steady, speed: 5 ft/s, direction: 270deg}
  turbulence: {severity: light}
end: {duration: 30, dt: 0.01}
seed: 1
