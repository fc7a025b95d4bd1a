# Recognition and translation on the built-in SYNTHETIC walker (no files needed): neutral
# against four styles, three actors x two trials each (six takes per class).
name: synthetic
neutral: {walker: {style: neutral, actors: 3, trials: 2, cycles: 4, fps: 30}}
styles:
  happy: {walker: {style: happy, actors: 3, trials: 2, cycles: 4, fps: 30}}
  sad: {walker: {style: sad, actors: 3, trials: 2, cycles: 4, fps: 30}}
  energetic: {walker: {style: energetic, actors: 3, trials: 2, cycles: 4, fps: 30}}
  tired: {walker: {style: tired, actors: 3, trials: 2, cycles: 4, fps: 30}}
cycles_per_class: 12
figures: {subspace: [energetic, tired], translation: {theme: happy}}
