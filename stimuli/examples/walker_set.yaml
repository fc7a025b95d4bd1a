# An example stimulus set on the built-in SYNTHETIC walker: no data folder needed.
name: walker-examples
seed: 7
scale: shared
outputs: [mp4, png, contact_sheet, trajectories]
defaults:
  cycle: auto
  camera: {azimuth: 15, elevation: 15}
  style: {width: 400, height: 300, mode: both, dot_radius: 3, line_width: 2}
  manipulations: {loops: 2, loop_blend: 3}
stimuli:
  - id: neutral
    walker: {style: neutral, cycles: 3, fps: 30}
  - id: sad
    walker: {style: sad, cycles: 3, fps: 30}
  - id: sad_inverted
    walker: {style: sad, cycles: 3, fps: 30}
    manipulations: {invert: true}
  - id: happy_scrambled_masked
    walker: {style: happy, cycles: 3, fps: 30}
    style: {mode: points}
    manipulations: {spatial_scramble: true, noise_dots: 20}
  - id: neutral_lifetime
    walker: {style: neutral, cycles: 3, fps: 30}
    style: {mode: points}
    manipulations: {lifetime_dots: 8, lifetime_frames: 4}
  - id: neutral_side_view
    walker: {style: neutral, cycles: 3, fps: 30}
    camera: {azimuth: 90, elevation: 0}
