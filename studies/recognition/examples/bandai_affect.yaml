# Happy and sad against normal (the HDM05 classes of Etemad 2014, 8.6) on the shared
# Bandai walks of dataset-1. dataset-1 has one normal take, so only the thesis protocol
# can run on it; the grouped protocol needs two takes of every class.
name: bandaiaffect
neutral: {clips: [../../../../shared/data/bandai/dataset-1/dataset-1_walk_normal_001.bvh]}
styles:
  happy: {folder: ../../../../shared/data/bandai/dataset-1, pattern: "dataset-1_walk_happy_*.bvh"}
  sad: {folder: ../../../../shared/data/bandai/dataset-1, pattern: "dataset-1_walk_sad_*.bvh"}
cycles_per_class: 9
pcs: 10
figures: {subspace: [happy, sad], translation: {theme: sad}}
