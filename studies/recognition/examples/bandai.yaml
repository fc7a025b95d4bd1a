# Recognition and translation of styles (Etemad 2014, chapter 8, Table 8.1) on the shared
# Bandai walks of dataset-2 (not in this repository: they lie at ../shared/data beside the
# checkout): normal against the six other styles, six takes each. 18 middle cycles per
# class, three from each take, so the grouped protocol has six folds of one take each.
name: bandai
neutral: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_normal_*.bvh"}
styles:
  active: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_active_*.bvh"}
  elderly: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_elderly_*.bvh"}
  exhausted: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_exhausted_*.bvh"}
  feminine: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_feminine_*.bvh"}
  masculine: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_masculine_*.bvh"}
  youthful: {folder: ../../../../shared/data/bandai/dataset-2, pattern: "dataset-2_walk_youthful_*.bvh"}
cycles_per_class: 18
pcs: 10
classifier: {goal: 0.0, spread: median, max_neurons: 10, selection: newrb}
translator: {goal: 0.0, spread: median, max_neurons: 10, selection: newrb}
figures: {subspace: [active, exhausted], translation: {theme: active}}
