"""What every package of affectlab stands on, kept apart from the computation on motion:

- :mod:`~motion_core.infrastructure.schema`: the one pydantic base of every file format
  (study YAMLs, data-set descriptions, saved models), strict and naming file, line and key;
- :mod:`~motion_core.infrastructure.yaml_loading`: YAML read with the line of every key;
- :mod:`~motion_core.infrastructure.storage`: durable, atomic writes and appends, and
  readers that name the file they fail on;
- :mod:`~motion_core.infrastructure.outputs`: the one rule of output folders (what a
  command may replace, and that no link leads out of them);
- :mod:`~motion_core.infrastructure.shipped`: the files shipped inside the packages
  (examples, the consent form, the editor's page), found through ``importlib.resources``;
- :mod:`~motion_core.infrastructure.docs`: the parameter texts that many docstrings share,
  written once (``fill_doc``).

It lives inside :mod:`motion_core` because the motion core is the bottom of the one-way
flow (files → motion_core → stimuli → studies → analysis): everything may import it, and
it imports nothing of affectlab but :mod:`motion_core.errors` and
:mod:`motion_core._checks`.
"""
