# A small recognition run on the SYNTHETIC walker (the demo's): neutral, happy and sad,
# two actors with one walk each, four cycles per class; runs in seconds.
name: synthetic
neutral: {walker: {style: neutral, actors: 2, trials: 1, cycles: 4, fps: 30}}
styles:
  happy: {walker: {style: happy, actors: 2, trials: 1, cycles: 4, fps: 30}}
  sad: {walker: {style: sad, actors: 2, trials: 1, cycles: 4, fps: 30}}
cycles_per_class: 4
figures: {subspace: [happy, sad], translation: {theme: sad}}
