# The numbers, figures and tables of Etemad (2014), chapters 4-9, as published, for
# 'affectlab reproduce' (studies/reproduce/published.py validates this file).
# Each value: what it is, the kind of number, the printed value (with its SD/SE, df and p
# as printed), the thesis's section, page and table or figure, the tolerance within which
# a reproduction agrees, and why one may differ ({data} names the data used) or why it
# cannot be reproduced at all. Items: every figure and table of the chapters, with our own
# description and, where it is not reproduced, the reason. Errata: mistakes of the thesis
# that affectlab corrects or reads around, with what each changes.
thesis: S. A. Etemad (2014), Perceptually Guided Processing of Style and Affect in Human Motion for Multimedia Applications,
  PhD thesis, Carleton University
chapters:
- number: 4
  title: Correlation optimized time warping
  items:
  - id: fig_4_1
    label: Fig. 4.1
    where: {section: '4.1', page: 62, item: Fig. 4.1}
    caption: Poses of three walks of one person at the same frame, out of step.
    reproduced: false
    reason: an illustration of misalignment on CMU walks; Fig. 4.7 shows the same on the data used
  - id: fig_4_2
    label: Fig. 4.2
    where: {section: '4.1', page: 63, item: Fig. 4.2}
    caption: A DTW correspondence path and the still frames it makes.
    reproduced: false
    reason: an illustration; the still frames of DTW and CTW are counted beside Fig. 4.14
  - id: fig_4_3
    label: Fig. 4.3
    where: {section: '4.1', page: 66, item: Fig. 4.3}
    caption: Schematic of the warping system.
    reproduced: false
    reason: a schematic
  - id: fig_4_4
    label: Fig. 4.4
    where: {section: 4.2.1, page: 67, item: Fig. 4.4}
    caption: A trajectory stretched and compressed linearly (UTW).
    reproduced: false
    reason: an illustration of UTW
  - id: fig_4_5
    label: Fig. 4.5
    where: {section: 4.2.1, page: 69, item: Fig. 4.5}
    caption: An input cut into segments that each stretch within the slack.
    reproduced: false
    reason: an illustration of the segments
  - id: fig_4_6
    label: Fig. 4.6
    where: {section: 4.2.2, page: 70, item: Fig. 4.6}
    caption: Pairs of hypothetical trajectories whose distance misleads.
    reproduced: false
    reason: hypothetical curves the thesis does not give; only its case (c), a shifted copy, is reproduced as a number
  - id: fig_4_7
    label: Fig. 4.7
    where: {section: 4.2.2, page: 72, item: Fig. 4.7}
    caption: Correlation of every posture of one walk with every posture of another, before and after CoTW; alignment raises
      the diagonal.
  - id: fig_4_8
    label: Fig. 4.8
    where: {section: '4.3', page: 77, item: Fig. 4.8}
    caption: CoTW of a sum of sinusoids onto a sinusoid with a segment length of 23 and growing slack.
  - id: fig_4_9
    label: Fig. 4.9
    where: {section: '4.3', page: 77, item: Fig. 4.9}
    caption: The same pair warped with different segment lengths; a segment longer than half the sequence does not warp.
  - id: fig_4_10
    label: Fig. 4.10
    where: {section: '4.3', page: 78, item: Fig. 4.10}
    caption: Correlation of the warped output with the reference over the (segment length, slack) grid, for one joint angle
      of a tired walk warped onto an energetic walk.
  - id: fig_4_11
    label: Fig. 4.11
    where: {section: '4.3', page: 81, item: Fig. 4.11}
    caption: The same joint angle warped with the parameters chosen without and with the distortion term of Eq. 4.8.
  - id: fig_4_12
    label: Fig. 4.12
    where: {section: '4.3', page: 81, item: Fig. 4.12}
    caption: The distortion h (Eq. 4.7) and correlation minus distortion over the same grid.
  - id: fig_4_13
    label: Fig. 4.13
    where: {section: '4.4', page: 84, item: Fig. 4.13}
    caption: References for many trajectories by the similarity index (Eq. 4.9), mean, median, maximum and minimum, and all
      trajectories warped onto the similarity index's choice.
  - id: fig_4_14
    label: Fig. 4.14
    where: {section: 4.5.1, page: 86, item: Fig. 4.14}
    caption: Normalised distance per frame per DOF and correlation with the reference for UTW, DTW, CTW and CoTW on pairs
      of sequences.
  - id: fig_4_15
    label: Fig. 4.15
    where: {section: 4.5.1, page: 88, item: Fig. 4.15}
    caption: Frames of CMU actions aligned by CoTW.
    reproduced: false
    reason: frames of Video Clip A (CMU actions)
  - id: fig_4_16
    label: Fig. 4.16
    where: {section: 4.5.1, page: 89, item: Fig. 4.16}
    caption: Frames where DTW and CTW misalign.
    reproduced: false
    reason: frames of Video Clip A (CMU actions)
  - id: fig_4_17
    label: Fig. 4.17
    where: {section: 4.5.2, page: 91, item: Fig. 4.17}
    caption: A dribble warped with full-body, leg and arm weights.
    reproduced: false
    reason: frames of Video Clip A; the weight presets are Table 4.2's (weight_preset)
  - id: fig_4_18
    label: Fig. 4.18
    where: {section: 4.5.2, page: 92, item: Fig. 4.18}
    caption: A walk warped with a segment of one stride and slack of segment minus 4.
    reproduced: false
    reason: frames of Video Clip A
  - id: fig_4_19
    label: Fig. 4.19
    where: {section: 4.5.3, page: 93, item: Fig. 4.19}
    caption: A neutral walk translated to marching and macho.
    reproduced: false
    reason: frames of a video; style translation is reproduced in chapter 6
  - id: table_4_1
    label: Table 4.1
    where: {section: 4.2.3, page: 75, item: Table 4.1}
    caption: The dynamic programme of CoTW.
    reproduced: false
    reason: 'an algorithm, not a result: implemented in motion_core.warping with its bounds corrected (see the errata)'
  - id: table_4_2
    label: Table 4.2
    where: {section: 4.5.2, page: 90, item: Table 4.2}
    caption: DOF weights for full-body, leg and arm warping.
    reproduced: false
    reason: 'a setting, not a result: motion_core.warping.weight_preset holds this table'
  - id: table_4_3
    label: Table 4.3
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    caption: Run time of UTW, DTW, CTW and CoTW (segment 40, slack 20) on six sequences of 310, 166, 155, 328, 228 and 102
      frames, mean and SD, measured in one run.
  values:
  - id: f4_6_a_top
    quantity: rho of the top pair of Fig. 4.6 (a)
    kind: rho
    value: -0.0587
    where: {section: 4.2.2, page: 70, item: Fig. 4.6}
    cannot: hypothetical curves, not given in the thesis
  - id: f4_6_a_bottom
    quantity: rho of the bottom pair of Fig. 4.6 (a)
    kind: rho
    value: 0.8231
    where: {section: 4.2.2, page: 70, item: Fig. 4.6}
    cannot: hypothetical curves, not given in the thesis
  - id: f4_6_b
    quantity: rho of a trajectory and its noisy copy, Fig. 4.6 (b)
    kind: rho
    value: 0.8231
    where: {section: 4.2.2, page: 70, item: Fig. 4.6}
    cannot: hypothetical curves, not given in the thesis
  - id: f4_6_c
    quantity: rho of a trajectory and its spatially shifted copy, Fig. 4.6 (c)
    kind: rho
    value: 1.0
    where: {section: 4.2.2, page: 70, item: Fig. 4.6}
    tolerance: {abs: 1.0e-09}
    differs: Pearson's rho ignores an offset; any difference is a bug
  - id: f4_8_delta
    quantity: slack beyond which the warp of Fig. 4.8 no longer changes (segment 23)
    kind: parameter
    value: 7
    where: {section: '4.3', page: 77, item: Fig. 4.8}
    tolerance: {abs: 0.0}
    differs: 'other signals: the thesis does not give its sinusoids, so where the warp stops changing is ours'
  - id: f4_9_lambda
    quantity: segment length that aligns the pair of Fig. 4.9 best
    kind: parameter
    value: 10
    where: {section: '4.3', page: 77, item: Fig. 4.9}
    tolerance: {abs: 2.0}
    differs: 'other signals: the thesis does not give its sinusoids'
  - id: f4_10_lambda
    quantity: segment length with the largest correlation, Fig. 4.10
    kind: parameter
    value: 16
    units: frames
    where: {section: '4.3', page: 78, item: Fig. 4.10}
    tolerance: {abs: 3.0}
    differs: 'other data: {data} instead of the thesis''s recordings; the best cell depends on the walks'' cadence and frame
      rate (thesis 120 fps HDM05/CMU-like, Bandai 30 fps)'
  - id: f4_10_delta
    quantity: slack with the largest correlation, Fig. 4.10
    kind: parameter
    value: 12
    units: frames
    where: {section: '4.3', page: 78, item: Fig. 4.10}
    tolerance: {abs: 3.0}
    differs: 'other data: {data} instead of the thesis''s recordings; the best cell depends on the walks'' cadence and frame
      rate'
  - id: f4_14_dist_all
    quantity: one-way ANOVA of normalised distance over UTW, DTW, CTW and CoTW
    kind: F
    value: 7.07
    df: [3, 20]
    p: '0.002'
    where: {section: 4.5.1, page: 86, item: Fig. 4.14}
    tolerance: {rel: 0.3}
    differs: 'other data: {data} instead of the thesis''s recordings (six walk pairs, not six CMU actions such as climbing
      a ladder)'
  - id: f4_14_dist_no_utw
    quantity: one-way ANOVA of normalised distance over DTW, CTW and CoTW
    kind: F
    value: 0.99
    df: [2, 15]
    p: '0.395'
    where: {section: 4.5.1, page: 86, item: Fig. 4.14}
    tolerance: {rel: 0.3}
    differs: 'other data: {data} instead of the thesis''s recordings (six walk pairs, not six CMU actions such as climbing
      a ladder)'
  - id: f4_14_corr_all
    quantity: one-way ANOVA of correlation over UTW, DTW, CTW and CoTW
    kind: F
    value: 9.56
    df: [3, 20]
    p: '0.0004'
    where: {section: 4.5.1, page: 86, item: Fig. 4.14}
    tolerance: {rel: 0.3}
    differs: 'other data: {data} instead of the thesis''s recordings (six walk pairs, not six CMU actions such as climbing
      a ladder)'
  - id: f4_14_corr_no_utw
    quantity: one-way ANOVA of correlation over DTW, CTW and CoTW
    kind: F
    value: 6.46
    df: [2, 15]
    p: '0.0095'
    where: {section: 4.5.1, page: 86, item: Fig. 4.14}
    tolerance: {rel: 0.3}
    differs: 'other data: {data} instead of the thesis''s recordings (six walk pairs, not six CMU actions such as climbing
      a ladder)'
  - id: t4_3_utw
    quantity: UTW run time, mean ± SD over the six sequences
    kind: time
    value: 0.02
    sd: 0.006
    units: s
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    tolerance: {rel: 0.5}
    differs: 'other implementation and machine: affectlab (Python, numba-compiled CoTW, dtw-python''s C DTW) on two shared
      cores, the thesis MATLAB in 2014'
  - id: t4_3_dtw
    quantity: DTW run time, mean ± SD over the six sequences
    kind: time
    value: 0.08
    sd: 0.04
    units: s
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    tolerance: {rel: 0.5}
    differs: 'other implementation and machine: affectlab (Python, numba-compiled CoTW, dtw-python''s C DTW) on two shared
      cores, the thesis MATLAB in 2014'
  - id: t4_3_ctw
    quantity: CTW run time, mean ± SD over the six sequences
    kind: time
    value: 1.25
    sd: 0.59
    units: s
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    tolerance: {rel: 0.5}
    differs: 'other implementation and machine: affectlab (Python, numba-compiled CoTW, dtw-python''s C DTW) on two shared
      cores, the thesis MATLAB in 2014'
  - id: t4_3_cotw
    quantity: CoTW run time, mean ± SD over the six sequences
    kind: time
    value: 10.01
    sd: 7.61
    units: s
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    tolerance: {rel: 0.5}
    differs: 'other implementation and machine: affectlab (Python, numba-compiled CoTW, dtw-python''s C DTW) on two shared
      cores, the thesis MATLAB in 2014'
  - id: t4_3_ratio_cotw_utw
    quantity: run time ratio CoTW over UTW (from Table 4.3's means)
    kind: ratio
    value: 500.5
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    tolerance: {rel: 0.5}
    differs: 'other implementation and machine: affectlab (Python, numba-compiled CoTW, dtw-python''s C DTW) on two shared
      cores, the thesis MATLAB in 2014'
  - id: t4_3_ratio_cotw_dtw
    quantity: run time ratio CoTW over DTW (from Table 4.3's means)
    kind: ratio
    value: 125.1
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    tolerance: {rel: 0.5}
    differs: 'other implementation and machine: affectlab (Python, numba-compiled CoTW, dtw-python''s C DTW) on two shared
      cores, the thesis MATLAB in 2014'
  - id: t4_3_ratio_ctw_dtw
    quantity: run time ratio CTW over DTW (from Table 4.3's means)
    kind: ratio
    value: 15.6
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    tolerance: {rel: 0.5}
    differs: 'other implementation and machine: affectlab (Python, numba-compiled CoTW, dtw-python''s C DTW) on two shared
      cores, the thesis MATLAB in 2014'
  - id: t4_3_ratio_cotw_ctw
    quantity: run time ratio CoTW over CTW (from Table 4.3's means)
    kind: ratio
    value: 8.0
    where: {section: 4.5.5, page: 96, item: Table 4.3}
    tolerance: {rel: 0.5}
    differs: 'other implementation and machine: affectlab (Python, numba-compiled CoTW, dtw-python''s C DTW) on two shared
      cores, the thesis MATLAB in 2014'
- number: 5
  title: Perception of affect from the motion of single and multiple limbs
  items:
  - id: fig_5_1
    label: Fig. 5.1
    where: {section: '5.1', page: 100, item: Fig. 5.1}
    caption: 'The question of the chapter: do limbs add up?'
    reproduced: false
    reason: a diagram
  - id: fig_5_2
    label: Fig. 5.2
    where: {section: 5.2.1, page: 102, item: Fig. 5.2}
    caption: The process of the study.
    reproduced: false
    reason: a diagram
  - id: fig_5_3
    label: Fig. 5.3
    where: {section: 5.2.2, page: 103, item: Fig. 5.3}
    caption: Marker trajectories of the neutral, happy and sad average cycles; closed loops show that the cycles repeat seamlessly.
  - id: fig_5_4
    label: Fig. 5.4
    where: {section: 5.2.2, page: 104, item: Fig. 5.4}
    caption: Key frames of the neutral, happy and sad average walks as point-light and stick figures.
  - id: fig_5_5
    label: Fig. 5.5
    where: {section: '5.3', page: 109, item: Fig. 5.5}
    caption: Mean normalised rating (± SE) of each region combination, happy and sad.
  - id: fig_5_6
    label: Fig. 5.6
    where: {section: '5.3', page: 110, item: Fig. 5.6}
    caption: Mean normalised rating (± SE) by the number of regions with affective motion.
  - id: fig_5_7
    label: Fig. 5.7
    where: {section: '5.3', page: 111, item: Fig. 5.7}
    caption: Perceived and calculated (sum of single-region means) ratings of the multi-region stimuli.
  - id: fig_5_8
    label: Fig. 5.8
    where: {section: '5.3', page: 112, item: Fig. 5.8}
    caption: Perceived against calculated ratings with regression lines, sad also capped at 1.
  - id: fig_5_9
    label: Fig. 5.9
    where: {section: '5.3', page: 113, item: Fig. 5.9}
    caption: Calculated minus perceived rating per combination and the average offset C.
  - id: table_5_1
    label: Table 5.1
    where: {section: 5.2.3, page: 106, item: Table 5.1}
    caption: The 4 single regions, 6 pairs and 4 triples.
    reproduced: false
    reason: 'the design, not a result: the additivity study''s ''table_5_1'' combinations, built as stimuli in chapter 5''s
      averages'
  - id: table_5_2
    label: Table 5.2
    where: {section: '5.3', page: 108, item: Table 5.2}
    caption: 'Validation: percent of participants naming each average walk as each class.'
  values:
  - id: ch5_participants
    quantity: participants
    kind: count
    value: 25
    where: {section: 5.2.4, page: 106, item: text}
    tolerance: {abs: 0.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: ch5_excluded
    quantity: participants excluded by the validation
    kind: count
    value: 3
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 0.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_happy_happy
    quantity: happy walk named happy
    kind: percent
    value: 96.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_happy_neutral
    quantity: happy walk named neutral
    kind: percent
    value: 4.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_happy_sad
    quantity: happy walk named sad
    kind: percent
    value: 0.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_neutral_happy
    quantity: neutral walk named happy
    kind: percent
    value: 0.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_neutral_neutral
    quantity: neutral walk named neutral
    kind: percent
    value: 92.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_neutral_sad
    quantity: neutral walk named sad
    kind: percent
    value: 8.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_sad_happy
    quantity: sad walk named happy
    kind: percent
    value: 0.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_sad_neutral
    quantity: sad walk named neutral
    kind: percent
    value: 0.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t5_2_sad_sad
    quantity: sad walk named sad
    kind: percent
    value: 100.0
    units: '%'
    where: {section: '5.3', page: 108, item: Table 5.2}
    tolerance: {abs: 4.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_5_anova_happy
    quantity: one-way ANOVA over the 14 region combinations, happy (ratings as independent)
    kind: F
    value: 20.07
    df: [13, 294]
    p: < 0.0001
    where: {section: '5.3', page: 109, item: Fig. 5.5}
    tolerance: {rel: 0.3}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_5_anova_sad
    quantity: one-way ANOVA over the 14 region combinations, sad (ratings as independent)
    kind: F
    value: 15.91
    df: [13, 294]
    p: < 0.0001
    where: {section: '5.3', page: 109, item: Fig. 5.5}
    tolerance: {rel: 0.3}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_6_anova_happy
    quantity: one-way ANOVA over the number of regions (1, 2, 3), happy
    kind: F
    value: 63.84
    df: [2, 63]
    p: < 0.0001
    where: {section: '5.3', page: 110, item: Fig. 5.6}
    tolerance: {rel: 0.3}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_6_anova_sad
    quantity: one-way ANOVA over the number of regions (1, 2, 3), sad
    kind: F
    value: 23.37
    df: [2, 63]
    p: < 0.0001
    where: {section: '5.3', page: 110, item: Fig. 5.6}
    tolerance: {rel: 0.3}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_5_interaction
    quantity: 'two-way ANOVA class x combination: interaction'
    kind: F
    value: 11.96
    df: [13, 588]
    p: < 0.0001
    where: {section: '5.3', page: 109, item: Fig. 5.5}
    tolerance: {rel: 0.3}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_7_rho_happy
    quantity: Pearson rho of calculated and perceived multi-region ratings, happy
    kind: rho
    value: 0.84
    where: {section: '5.3', page: 111, item: Fig. 5.7}
    tolerance: {abs: 0.08}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_7_rho_sad
    quantity: Pearson rho of calculated and perceived multi-region ratings, sad
    kind: rho
    value: 0.85
    where: {section: '5.3', page: 111, item: Fig. 5.7}
    tolerance: {abs: 0.08}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_7_rho_sad_capped
    quantity: Pearson rho of calculated and perceived multi-region ratings, sad, calculated capped at 1
    kind: rho
    value: 0.92
    where: {section: '5.3', page: 111, item: Fig. 5.7}
    tolerance: {abs: 0.08}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_8_slope_happy
    quantity: 'regression line of Fig. 5.8 (happy): slope'
    kind: slope
    value: 0.96
    where: {section: '5.3', page: 112, item: Fig. 5.8}
    tolerance: {abs: 0.15}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: regression_direction
  - id: f5_8_intercept_happy
    quantity: 'regression line of Fig. 5.8 (happy): intercept'
    kind: intercept
    value: 0.04
    where: {section: '5.3', page: 112, item: Fig. 5.8}
    tolerance: {abs: 0.1}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: regression_direction
  - id: f5_8_slope_sad
    quantity: 'regression line of Fig. 5.8 (sad): slope'
    kind: slope
    value: 1.29
    where: {section: '5.3', page: 112, item: Fig. 5.8}
    tolerance: {abs: 0.15}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: regression_direction
  - id: f5_8_intercept_sad
    quantity: 'regression line of Fig. 5.8 (sad): intercept'
    kind: intercept
    value: 0.19
    where: {section: '5.3', page: 112, item: Fig. 5.8}
    tolerance: {abs: 0.1}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: regression_direction
  - id: f5_8_slope_sad_capped
    quantity: 'regression line of Fig. 5.8 (sad, capped at 1): slope'
    kind: slope
    value: 0.79
    where: {section: '5.3', page: 112, item: Fig. 5.8}
    tolerance: {abs: 0.15}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: regression_direction
  - id: f5_8_intercept_sad_capped
    quantity: 'regression line of Fig. 5.8 (sad, capped at 1): intercept'
    kind: intercept
    value: 0.4
    where: {section: '5.3', page: 112, item: Fig. 5.8}
    tolerance: {abs: 0.1}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: regression_direction
  - id: f5_9_c_happy
    quantity: offset C, mean of calculated minus perceived (happy)
    kind: offset
    value: 0.0168
    where: {section: '5.3', page: 113, item: Fig. 5.9}
    tolerance: {abs: 0.03}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: eq_5_2_max
  - id: f5_9_se_happy
    quantity: standard error of C over the combinations (happy)
    kind: se
    value: 0.0288
    where: {section: '5.3', page: 113, item: Fig. 5.9}
    tolerance: {abs: 0.015}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_9_c_sad
    quantity: offset C, mean of calculated minus perceived (sad)
    kind: offset
    value: 0.3769
    where: {section: '5.3', page: 113, item: Fig. 5.9}
    tolerance: {abs: 0.03}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: eq_5_2_max
  - id: f5_9_se_sad
    quantity: standard error of C over the combinations (sad)
    kind: se
    value: 0.0486
    where: {section: '5.3', page: 113, item: Fig. 5.9}
    tolerance: {abs: 0.015}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: f5_9_c_sad_capped
    quantity: offset C, mean of calculated minus perceived (sad, capped at 1)
    kind: offset
    value: 0.268
    where: {section: '5.3', page: 113, item: Fig. 5.9}
    tolerance: {abs: 0.03}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
    erratum: eq_5_2_max
  - id: f5_9_se_sad_capped
    quantity: standard error of C over the combinations (sad, capped at 1)
    kind: se
    value: 0.0225
    where: {section: '5.3', page: 113, item: Fig. 5.9}
    tolerance: {abs: 0.015}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
- number: 6
  title: Extracting movement, posture and temporal secondary features
  items:
  - id: fig_6_1
    label: Fig. 6.1
    where: {section: '6.1', page: 117, item: Fig. 6.1}
    caption: The extraction process.
    reproduced: false
    reason: a schematic
  - id: fig_6_2
    label: Fig. 6.2
    where: {section: 6.3.2, page: 128, item: Fig. 6.2}
    caption: Correlation of the cue spline with the warped neutral against the cue rate omega, for several joint angles of
      a stylistic walk.
  - id: fig_6_3
    label: Fig. 6.3
    where: {section: 6.3.2, page: 129, item: Fig. 6.3}
    caption: A joint angle, its cue spline at the chosen rate and the movement feature (input minus spline).
  - id: fig_6_4
    label: Fig. 6.4
    where: {section: 6.3.3, page: 131, item: Fig. 6.4}
    caption: 'The posture feature: mean offset of the spline from the neutral per segment, smoothed.'
  - id: fig_6_5
    label: Fig. 6.5
    where: {section: 6.3.4, page: 133, item: Fig. 6.5}
    caption: The uniform time feature of one cycle played at different speeds.
  - id: fig_6_6
    label: Fig. 6.6
    where: {section: 6.4.1, page: 135, item: Fig. 6.6}
    caption: Mean chosen cue rate omega (± SE over DOFs) per stylistic input.
  - id: fig_6_7
    label: Fig. 6.7
    where: {section: 6.4.2, page: 137, item: Fig. 6.7}
    caption: CMU translation outputs.
    reproduced: false
    reason: frames of Video Clip C (CMU data)
  - id: fig_6_8
    label: Fig. 6.8
    where: {section: 6.4.2, page: 138, item: Fig. 6.8}
    caption: Carleton translation outputs.
    reproduced: false
    reason: frames of Video Clip C (Carleton data)
  - id: table_6_1
    label: Table 6.1
    where: {section: '6.4', page: 134, item: Table 6.1}
    caption: The CMU walks used.
    reproduced: false
    reason: a list of inputs; the inputs used here are named beside Table 6.3
  - id: table_6_2
    label: Table 6.2
    where: {section: '6.4', page: 134, item: Table 6.2}
    caption: The Carleton walks, jumps and runs used.
    reproduced: false
    reason: a list of inputs; the inputs used here are named beside Table 6.3
  - id: table_6_3
    label: Table 6.3
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    caption: The uniform time feature (input frames over neutral frames, Eq. 6.29) of each stylistic input.
  - id: table_6_4
    label: Table 6.4
    where: {section: 6.4.2, page: 140, item: Table 6.4}
    caption: Recognition of the translated CMU styles by 10 raters.
  - id: table_6_5
    label: Table 6.5
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    caption: Recognition of the translated Carleton styles by 10 raters.
  values:
  - id: t6_3_2
    quantity: uniform time feature of input 2 (CMU sad walk)
    kind: ratio
    value: 1.23
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    tolerance: {abs: 0.1}
    differs: 'other data: {data} instead of the thesis''s recordings; a style''s speed relative to neutral differs between
      actors'
  - id: t6_3_3
    quantity: uniform time feature of input 3 (CMU macho walk)
    kind: ratio
    value: 1.19
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    tolerance: {abs: 0.1}
    differs: 'other data: {data} instead of the thesis''s recordings; a style''s speed relative to neutral differs between
      actors'
  - id: t6_3_4
    quantity: uniform time feature of input 4 (CMU drunk walk)
    kind: ratio
    value: 1.65
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    cannot: the shared Bandai data (and the walker) have no drunk walks
  - id: t6_3_5
    quantity: uniform time feature of input 5 (CMU lavish walk)
    kind: ratio
    value: 0.98
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    cannot: the shared Bandai data (and the walker) have no lavish walks
  - id: t6_3_7
    quantity: uniform time feature of input 7 (Carleton tired walk)
    kind: ratio
    value: 1.09
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    tolerance: {abs: 0.1}
    differs: 'other data: {data} instead of the thesis''s recordings; a style''s speed relative to neutral differs between
      actors'
  - id: t6_3_8
    quantity: uniform time feature of input 8 (Carleton energetic walk)
    kind: ratio
    value: 0.75
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    tolerance: {abs: 0.1}
    differs: 'other data: {data} instead of the thesis''s recordings; a style''s speed relative to neutral differs between
      actors'
  - id: t6_3_9
    quantity: uniform time feature of input 9 (Carleton neutral jump)
    kind: ratio
    value: 1.0
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    cannot: the shared Bandai data (and the walker) have no jumps
    erratum: table_6_3_index_9
  - id: t6_3_10
    quantity: uniform time feature of input 10 (Carleton tired jump)
    kind: ratio
    value: 1.02
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    cannot: the shared Bandai data (and the walker) have no jumps
  - id: t6_3_11
    quantity: uniform time feature of input 11 (Carleton energetic jump)
    kind: ratio
    value: 0.95
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    cannot: the shared Bandai data (and the walker) have no jumps
  - id: t6_3_13
    quantity: uniform time feature of input 13 (Carleton tired run)
    kind: ratio
    value: 1.05
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    cannot: the shared Bandai data (and the walker) have no runs
  - id: t6_3_14
    quantity: uniform time feature of input 14 (Carleton energetic run)
    kind: ratio
    value: 0.84
    where: {section: 6.4.1, page: 135, item: Table 6.3}
    cannot: the shared Bandai data (and the walker) have no runs
  - id: f6_3_omega
    quantity: cue rate of the example trajectory of Fig. 6.3
    kind: frequency
    value: 3.0
    units: Hz
    where: {section: 6.3.2, page: 129, item: Fig. 6.3}
    tolerance: {abs: 1.5}
    differs: 'other data: {data} instead of the thesis''s recordings'
    erratum: fig_6_2_range
  - id: f6_6_anova_dof_cmu
    quantity: one-way ANOVA of the chosen omega over DOFs, CMU inputs
    kind: F
    value: 1.2
    df: [75, 228]
    p: '0.158'
    where: {section: 6.4.1, page: 135, item: Fig. 6.6}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings (stand-ins for the CMU walks and for the Carleton inputs;
      another skeleton, so other DOF counts)'
  - id: f6_6_anova_dof_carleton
    quantity: one-way ANOVA of the chosen omega over DOFs, Carleton inputs
    kind: F
    value: 1.31
    df: [51, 260]
    p: '0.091'
    where: {section: 6.4.1, page: 135, item: Fig. 6.6}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings (stand-ins for the CMU walks and for the Carleton inputs;
      another skeleton, so other DOF counts)'
  - id: f6_6_anova_input_cmu
    quantity: one-way ANOVA of the chosen omega over inputs, CMU
    kind: F
    value: 19.6
    df: [3, 300]
    p: < 0.0001
    where: {section: 6.4.1, page: 135, item: Fig. 6.6}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings (stand-ins for the CMU walks and for the Carleton inputs;
      another skeleton, so other DOF counts)'
  - id: f6_6_anova_input_carleton
    quantity: one-way ANOVA of the chosen omega over inputs, Carleton
    kind: F
    value: 9.49
    df: [5, 306]
    p: < 0.0001
    where: {section: 6.4.1, page: 135, item: Fig. 6.6}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings (stand-ins for the CMU walks and for the Carleton inputs;
      another skeleton, so other DOF counts)'
  - id: ch6_raters
    quantity: raters of the translations
    kind: count
    value: 10
    where: {section: 6.4.2, page: 140, item: text}
    tolerance: {abs: 0.0}
    differs: simulated raters set to the thesis's rates; the translated stimuli come from {data}
  - id: t6_4_sad_sad
    quantity: translated sad named sad
    kind: proportion
    value: 0.8
    where: {section: 6.4.2, page: 140, item: Table 6.4}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translated stimuli come from {data}
  - id: t6_4_sad_neutral
    quantity: translated sad named neutral
    kind: proportion
    value: 0.2
    where: {section: 6.4.2, page: 140, item: Table 6.4}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translated stimuli come from {data}
  - id: t6_4_macho_macho
    quantity: translated macho named macho
    kind: proportion
    value: 1.0
    where: {section: 6.4.2, page: 140, item: Table 6.4}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translated stimuli come from {data}
  - id: t6_4_drunk_drunk
    quantity: translated drunk named drunk
    kind: proportion
    value: 1.0
    where: {section: 6.4.2, page: 140, item: Table 6.4}
    cannot: the shared Bandai data (and the walker) have no drunk walks to translate
  - id: t6_4_lavish_lavish
    quantity: translated lavish named lavish
    kind: proportion
    value: 1.0
    where: {section: 6.4.2, page: 140, item: Table 6.4}
    cannot: the shared Bandai data (and the walker) have no lavish walks to translate
  - id: t6_5_wtired_wtired
    quantity: translated tired walk named tired walk
    kind: proportion
    value: 0.8
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translated stimuli come from {data}
  - id: t6_5_wtired_wneutral
    quantity: translated tired walk named neutral walk
    kind: proportion
    value: 0.2
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translated stimuli come from {data}
  - id: t6_5_wenergetic_wenergetic
    quantity: translated energetic walk named energetic walk
    kind: proportion
    value: 0.9
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translated stimuli come from {data}
  - id: t6_5_wenergetic_wneutral
    quantity: translated energetic walk named neutral walk
    kind: proportion
    value: 0.1
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translated stimuli come from {data}
  - id: t6_5_jtired_jtired
    quantity: translated tired jump named tired jump
    kind: proportion
    value: 1.0
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    cannot: the shared Bandai data (and the walker) have no jumps to translate
  - id: t6_5_jenergetic_jenergetic
    quantity: translated energetic jump named energetic jump
    kind: proportion
    value: 0.9
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    cannot: the shared Bandai data (and the walker) have no jumps to translate
  - id: t6_5_jenergetic_jneutral
    quantity: translated energetic jump named neutral jump
    kind: proportion
    value: 0.1
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    cannot: the shared Bandai data (and the walker) have no jumps to translate
  - id: t6_5_rtired_rtired
    quantity: translated tired run named tired run
    kind: proportion
    value: 1.0
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    cannot: the shared Bandai data (and the walker) have no runs to translate
  - id: t6_5_renergetic_renergetic
    quantity: translated energetic run named energetic run
    kind: proportion
    value: 0.7
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    cannot: the shared Bandai data (and the walker) have no runs to translate
  - id: t6_5_renergetic_rneutral
    quantity: translated energetic run named neutral run
    kind: proportion
    value: 0.3
    where: {section: 6.4.2, page: 140, item: Table 6.5}
    cannot: the shared Bandai data (and the walker) have no runs to translate
- number: 7
  title: Expert-driven perceptual shortcuts for synthesis of secondary features
  items:
  - id: fig_7_1
    label: Fig. 7.1
    where: {section: '7.2', page: 145, item: Fig. 7.1}
    caption: The HDM05 body model and its axes.
    reproduced: false
    reason: a drawing of the thesis's skeleton
  - id: fig_7_2
    label: Fig. 7.2
    where: {section: '7.2', page: 145, item: Fig. 7.2}
    caption: Frames of the neutral average input.
    reproduced: false
    reason: frames of Video Clip D; the neutral average used here is drawn in Fig. 5.4
  - id: fig_7_3
    label: Fig. 7.3
    where: {section: '7.2', page: 146, item: Fig. 7.3}
    caption: The process of the study.
    reproduced: false
    reason: a schematic
  - id: fig_7_4
    label: Fig. 7.4
    where: {section: '7.3', page: 148, item: Fig. 7.4}
    caption: Two secondary-feature trajectories of an energetic walk and their fits by 5 Gaussian RBFs.
  - id: fig_7_5
    label: Fig. 7.5
    where: {section: '7.3', page: 149, item: Fig. 7.5}
    caption: Mean RMSE per DOF of RBF fits of the secondary features against the number of RBFs, per style.
  - id: fig_7_6
    label: Fig. 7.6
    where: {section: '7.4', page: 151, item: Fig. 7.6}
    caption: The thesis's MATLAB GUI.
    reproduced: false
    reason: a screenshot of the thesis's MATLAB GUI; affectlab's own expert editor is 'affectlab editor' (docs/editor.md)
  - id: fig_7_7
    label: Fig. 7.7
    where: {section: 7.5.2, page: 153, item: Fig. 7.7}
    caption: How the GUI is used.
    reproduced: false
    reason: a diagram
  - id: fig_7_8
    label: Fig. 7.8
    where: {section: 7.6.2, page: 156, item: Fig. 7.8}
    caption: Number of (simulated) experts who modified each body part, per theme.
  - id: fig_7_9
    label: Fig. 7.9
    where: {section: 7.6.3, page: 158, item: Fig. 7.9}
    caption: The four common feature shapes.
    reproduced: false
    reason: an illustration of the shape types; their counts are Table 7.3 and the numbers in Fig. 7.10
  - id: fig_7_10
    label: Fig. 7.10
    where: {section: 7.6.3, page: 162, item: Fig. 7.10}
    caption: Normalised peak intensity of the top ten aggregated features per theme, with the shape type of each.
  - id: fig_7_11
    label: Fig. 7.11
    where: {section: 7.6.4, page: 164, item: Fig. 7.11}
    caption: Frames of synthesised walks.
    reproduced: false
    reason: frames of Video Clip D
  - id: fig_7_12
    label: Fig. 7.12
    where: {section: 7.6.4, page: 165, item: Fig. 7.12}
    caption: Mean rating of synthesised walks by weight w and number of features k, per theme.
  - id: fig_7_13
    label: Fig. 7.13
    where: {section: 7.6.5, page: 167, item: Fig. 7.13}
    caption: Frames of inverted walks.
    reproduced: false
    reason: frames of Video Clip D
  - id: fig_7_14
    label: Fig. 7.14
    where: {section: 7.6.5, page: 168, item: Fig. 7.14}
    caption: 'Mean rating of walks synthesised with w = -0.7 on the bipolar scale: the opposite theme is seen.'
  - id: fig_7_15
    label: Fig. 7.15
    where: {section: 7.7.1, page: 170, item: Fig. 7.15}
    caption: A modified circumplex of affect.
    reproduced: false
    reason: a conceptual diagram
  - id: table_7_1
    label: Table 7.1
    where: {section: '7.3', page: 149, item: Table 7.1}
    caption: RMSE per DOF of RBF fits with M = 1, 3, 5, 7 per style, and the share of raters who recognised the refitted walk.
  - id: table_7_2
    label: Table 7.2
    where: {section: 7.6.1, page: 155, item: Table 7.2}
    caption: Validation of the neutral input walk by 16 raters.
  - id: table_7_3
    label: Table 7.3
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    caption: Percentage of movement and posture features per theme in the experts' sets.
  - id: table_7_4
    label: Table 7.4
    where: {section: 7.6.3, page: 161, item: Table 7.4}
    caption: The ten features most often used per theme (aggregated over experts, Eq. 7.5).
  - id: table_7_5
    label: Table 7.5
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    caption: Two-way ANOVA of weight and number of features per theme (ratings as independent).
  values:
  - id: t7_1_rmse_happy_m1
    quantity: RMSE per DOF with M = 1 RBFs, happy
    kind: rmse
    value: 5.62
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_happy_m3
    quantity: RMSE per DOF with M = 3 RBFs, happy
    kind: rmse
    value: 4.35
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_happy_m5
    quantity: RMSE per DOF with M = 5 RBFs, happy
    kind: rmse
    value: 4.16
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_happy_m7
    quantity: RMSE per DOF with M = 7 RBFs, happy
    kind: rmse
    value: 3.99
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_perc_happy_m1
    quantity: share of 5 raters recognising the walk refitted with M = 1, happy
    kind: proportion
    value: 0.4
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_happy_m3
    quantity: share of 5 raters recognising the walk refitted with M = 3, happy
    kind: proportion
    value: 0.8
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_happy_m5
    quantity: share of 5 raters recognising the walk refitted with M = 5, happy
    kind: proportion
    value: 0.8
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_happy_m7
    quantity: share of 5 raters recognising the walk refitted with M = 7, happy
    kind: proportion
    value: 0.8
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_rmse_sad_m1
    quantity: RMSE per DOF with M = 1 RBFs, sad
    kind: rmse
    value: 5.6
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_sad_m3
    quantity: RMSE per DOF with M = 3 RBFs, sad
    kind: rmse
    value: 3.94
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_sad_m5
    quantity: RMSE per DOF with M = 5 RBFs, sad
    kind: rmse
    value: 3.91
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_sad_m7
    quantity: RMSE per DOF with M = 7 RBFs, sad
    kind: rmse
    value: 3.86
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_perc_sad_m1
    quantity: share of 5 raters recognising the walk refitted with M = 1, sad
    kind: proportion
    value: 0.4
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_sad_m3
    quantity: share of 5 raters recognising the walk refitted with M = 3, sad
    kind: proportion
    value: 0.8
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_sad_m5
    quantity: share of 5 raters recognising the walk refitted with M = 5, sad
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_sad_m7
    quantity: share of 5 raters recognising the walk refitted with M = 7, sad
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_rmse_energetic_m1
    quantity: RMSE per DOF with M = 1 RBFs, energetic
    kind: rmse
    value: 4.91
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_energetic_m3
    quantity: RMSE per DOF with M = 3 RBFs, energetic
    kind: rmse
    value: 3.31
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_energetic_m5
    quantity: RMSE per DOF with M = 5 RBFs, energetic
    kind: rmse
    value: 3.01
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_energetic_m7
    quantity: RMSE per DOF with M = 7 RBFs, energetic
    kind: rmse
    value: 2.65
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_perc_energetic_m1
    quantity: share of 5 raters recognising the walk refitted with M = 1, energetic
    kind: proportion
    value: 0.6
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_energetic_m3
    quantity: share of 5 raters recognising the walk refitted with M = 3, energetic
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_energetic_m5
    quantity: share of 5 raters recognising the walk refitted with M = 5, energetic
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_energetic_m7
    quantity: share of 5 raters recognising the walk refitted with M = 7, energetic
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_rmse_tired_m1
    quantity: RMSE per DOF with M = 1 RBFs, tired
    kind: rmse
    value: 5.09
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_tired_m3
    quantity: RMSE per DOF with M = 3 RBFs, tired
    kind: rmse
    value: 4.01
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_tired_m5
    quantity: RMSE per DOF with M = 5 RBFs, tired
    kind: rmse
    value: 3.9
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_tired_m7
    quantity: RMSE per DOF with M = 7 RBFs, tired
    kind: rmse
    value: 3.75
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_perc_tired_m1
    quantity: share of 5 raters recognising the walk refitted with M = 1, tired
    kind: proportion
    value: 0.6
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_tired_m3
    quantity: share of 5 raters recognising the walk refitted with M = 3, tired
    kind: proportion
    value: 0.8
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_tired_m5
    quantity: share of 5 raters recognising the walk refitted with M = 5, tired
    kind: proportion
    value: 0.8
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_tired_m7
    quantity: share of 5 raters recognising the walk refitted with M = 7, tired
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_rmse_feminine_m1
    quantity: RMSE per DOF with M = 1 RBFs, feminine
    kind: rmse
    value: 5.41
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_feminine_m3
    quantity: RMSE per DOF with M = 3 RBFs, feminine
    kind: rmse
    value: 3.29
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_feminine_m5
    quantity: RMSE per DOF with M = 5 RBFs, feminine
    kind: rmse
    value: 3.06
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_feminine_m7
    quantity: RMSE per DOF with M = 7 RBFs, feminine
    kind: rmse
    value: 2.67
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_perc_feminine_m1
    quantity: share of 5 raters recognising the walk refitted with M = 1, feminine
    kind: proportion
    value: 0.6
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_feminine_m3
    quantity: share of 5 raters recognising the walk refitted with M = 3, feminine
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_feminine_m5
    quantity: share of 5 raters recognising the walk refitted with M = 5, feminine
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_feminine_m7
    quantity: share of 5 raters recognising the walk refitted with M = 7, feminine
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_rmse_masculine_m1
    quantity: RMSE per DOF with M = 1 RBFs, masculine
    kind: rmse
    value: 4.9
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_masculine_m3
    quantity: RMSE per DOF with M = 3 RBFs, masculine
    kind: rmse
    value: 3.32
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_masculine_m5
    quantity: RMSE per DOF with M = 5 RBFs, masculine
    kind: rmse
    value: 2.91
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_masculine_m7
    quantity: RMSE per DOF with M = 7 RBFs, masculine
    kind: rmse
    value: 2.46
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_perc_masculine_m1
    quantity: share of 5 raters recognising the walk refitted with M = 1, masculine
    kind: proportion
    value: 0.4
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_masculine_m3
    quantity: share of 5 raters recognising the walk refitted with M = 3, masculine
    kind: proportion
    value: 0.8
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_masculine_m5
    quantity: share of 5 raters recognising the walk refitted with M = 5, masculine
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_masculine_m7
    quantity: share of 5 raters recognising the walk refitted with M = 7, masculine
    kind: proportion
    value: 1.0
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_rmse_average_m1
    quantity: RMSE per DOF with M = 1 RBFs, average
    kind: rmse
    value: 5.25
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_average_m3
    quantity: RMSE per DOF with M = 3 RBFs, average
    kind: rmse
    value: 3.7
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_average_m5
    quantity: RMSE per DOF with M = 5 RBFs, average
    kind: rmse
    value: 3.49
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_rmse_average_m7
    quantity: RMSE per DOF with M = 7 RBFs, average
    kind: rmse
    value: 3.23
    units: deg
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings; the feature size depends on how far the actor''s style
      departs from neutral'
  - id: t7_1_perc_average_m1
    quantity: share of 5 raters recognising the walk refitted with M = 1, average
    kind: proportion
    value: 0.5
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_average_m3
    quantity: share of 5 raters recognising the walk refitted with M = 3, average
    kind: proportion
    value: 0.87
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_average_m5
    quantity: share of 5 raters recognising the walk refitted with M = 5, average
    kind: proportion
    value: 0.93
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_1_perc_average_m7
    quantity: share of 5 raters recognising the walk refitted with M = 7, average
    kind: proportion
    value: 0.97
    where: {section: '7.3', page: 149, item: Table 7.1}
    tolerance: {abs: 0.2}
    differs: 'simulated raters set to the thesis''s rates (5 raters: steps of 0.2)'
  - id: t7_2_neutral
    quantity: neutral input named neutral
    kind: percent
    value: 75.0
    units: '%'
    where: {section: 7.6.1, page: 155, item: Table 7.2}
    tolerance: {abs: 6.25}
    differs: simulated raters set to the thesis's rates
  - id: t7_2_happy
    quantity: neutral input named happy
    kind: percent
    value: 6.25
    units: '%'
    where: {section: 7.6.1, page: 155, item: Table 7.2}
    tolerance: {abs: 6.25}
    differs: simulated raters set to the thesis's rates
  - id: t7_2_sad
    quantity: neutral input named sad
    kind: percent
    value: 6.25
    units: '%'
    where: {section: 7.6.1, page: 155, item: Table 7.2}
    tolerance: {abs: 6.25}
    differs: simulated raters set to the thesis's rates
  - id: t7_2_energetic
    quantity: neutral input named energetic
    kind: percent
    value: 0.0
    units: '%'
    where: {section: 7.6.1, page: 155, item: Table 7.2}
    tolerance: {abs: 6.25}
    differs: simulated raters set to the thesis's rates
  - id: t7_2_tired
    quantity: neutral input named tired
    kind: percent
    value: 6.25
    units: '%'
    where: {section: 7.6.1, page: 155, item: Table 7.2}
    tolerance: {abs: 6.25}
    differs: simulated raters set to the thesis's rates
  - id: t7_2_feminine
    quantity: neutral input named feminine
    kind: percent
    value: 0.0
    units: '%'
    where: {section: 7.6.1, page: 155, item: Table 7.2}
    tolerance: {abs: 6.25}
    differs: simulated raters set to the thesis's rates
  - id: t7_2_masculine
    quantity: neutral input named masculine
    kind: percent
    value: 6.25
    units: '%'
    where: {section: 7.6.1, page: 155, item: Table 7.2}
    tolerance: {abs: 6.25}
    differs: simulated raters set to the thesis's rates
  - id: t7_3_movement_happy
    quantity: movement features, happy
    kind: percent
    value: 71.4
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_posture_happy
    quantity: posture features, happy
    kind: percent
    value: 28.6
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_movement_sad
    quantity: movement features, sad
    kind: percent
    value: 24.5
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_posture_sad
    quantity: posture features, sad
    kind: percent
    value: 75.5
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_movement_energetic
    quantity: movement features, energetic
    kind: percent
    value: 86.0
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_posture_energetic
    quantity: posture features, energetic
    kind: percent
    value: 14.0
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_movement_tired
    quantity: movement features, tired
    kind: percent
    value: 22.9
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
    erratum: table_7_3_tired
  - id: t7_3_posture_tired
    quantity: posture features, tired
    kind: percent
    value: 87.1
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
    erratum: table_7_3_tired
  - id: t7_3_movement_feminine
    quantity: movement features, feminine
    kind: percent
    value: 59.0
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_posture_feminine
    quantity: posture features, feminine
    kind: percent
    value: 41.0
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_movement_masculine
    quantity: movement features, masculine
    kind: percent
    value: 67.3
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_3_posture_masculine
    quantity: posture features, masculine
    kind: percent
    value: 32.7
    units: '%'
    where: {section: 7.6.3, page: 160, item: Table 7.3}
    tolerance: {abs: 10.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_4_happy
    quantity: entries of the thesis's top ten for happy found in the reproduced top ten
    kind: count
    value: 10
    where: {section: 7.6.3, page: 161, item: Table 7.4}
    tolerance: {abs: 2.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_4_sad
    quantity: entries of the thesis's top ten for sad found in the reproduced top ten
    kind: count
    value: 10
    where: {section: 7.6.3, page: 161, item: Table 7.4}
    tolerance: {abs: 2.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_4_energetic
    quantity: entries of the thesis's top ten for energetic found in the reproduced top ten
    kind: count
    value: 10
    where: {section: 7.6.3, page: 161, item: Table 7.4}
    tolerance: {abs: 2.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_4_tired
    quantity: entries of the thesis's top ten for tired found in the reproduced top ten
    kind: count
    value: 10
    where: {section: 7.6.3, page: 161, item: Table 7.4}
    tolerance: {abs: 2.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_4_feminine
    quantity: entries of the thesis's top ten for feminine found in the reproduced top ten
    kind: count
    value: 10
    where: {section: 7.6.3, page: 161, item: Table 7.4}
    tolerance: {abs: 2.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: t7_4_masculine
    quantity: entries of the thesis's top ten for masculine found in the reproduced top ten
    kind: count
    value: 10
    where: {section: 7.6.3, page: 161, item: Table 7.4}
    tolerance: {abs: 2.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: f7_8_anova_parts
    quantity: one-way ANOVA of the number of experts over 11 body parts (six themes)
    kind: F
    value: 3.02
    df: [10, 55]
    p: < 0.01
    where: {section: 7.6.2, page: 156, item: Fig. 7.8}
    tolerance: {rel: 0.5}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: f7_8_anova_themes
    quantity: one-way ANOVA of the number of experts over the six themes
    kind: F
    value: 0.62
    df: [5, 60]
    p: n.s.
    where: {section: 7.6.2, page: 156, item: Fig. 7.8}
    tolerance: {abs: 1.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: f7_8_sad_shoulders
    quantity: experts (of 11) who modified the shoulders for sad
    kind: count
    value: 11
    where: {section: 7.6.2, page: 156, item: Fig. 7.8}
    tolerance: {abs: 1.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: f7_8_sad_neck
    quantity: experts (of 11) who modified the neck for sad
    kind: count
    value: 11
    where: {section: 7.6.2, page: 156, item: Fig. 7.8}
    tolerance: {abs: 1.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: ch7_experts
    quantity: experienced animators (experts)
    kind: count
    value: 11
    where: {section: 7.5.1, page: 152, item: text}
    tolerance: {abs: 0.0}
    differs: simulated experts whose sets follow Table 7.4 (the thesis publishes no RBF parameters); the neutral average comes
      from {data}
  - id: ch7_raters
    quantity: naive raters of the synthesised walks
    kind: count
    value: 16
    where: {section: 7.5.1, page: 152, item: text}
    tolerance: {abs: 0.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: ch7_feedback_findings
    quantity: animators' rating of the findings' usefulness
    kind: percent
    value: 74.0
    units: '%'
    where: {section: 7.6.6, page: 168, item: text}
    cannot: the opinion of the thesis's animators about the study; no method produces it
  - id: ch7_feedback_system
    quantity: animators' rating of an autonomous system's potential
    kind: percent
    value: 75.3
    units: '%'
    where: {section: 7.6.6, page: 168, item: text}
    cannot: the opinion of the thesis's animators about the study; no method produces it
  - id: t7_5_happy_w
    quantity: effect of the weight w, happy
    kind: F
    value: 29.38
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_happy_k
    quantity: effect of the number of features k, happy
    kind: F
    value: 41.73
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_happy_wk
    quantity: interaction w x k, happy
    kind: F
    value: 0.82
    df: [9, 240]
    p: n.s.
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {abs: 1.2}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_sad_w
    quantity: effect of the weight w, sad
    kind: F
    value: 48.33
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_sad_k
    quantity: effect of the number of features k, sad
    kind: F
    value: 27.54
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_sad_wk
    quantity: interaction w x k, sad
    kind: F
    value: 0.73
    df: [9, 240]
    p: n.s.
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {abs: 1.2}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_energetic_w
    quantity: effect of the weight w, energetic
    kind: F
    value: 65.89
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_energetic_k
    quantity: effect of the number of features k, energetic
    kind: F
    value: 42.01
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_energetic_wk
    quantity: interaction w x k, energetic
    kind: F
    value: 1.25
    df: [9, 240]
    p: n.s.
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {abs: 1.2}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_tired_w
    quantity: effect of the weight w, tired
    kind: F
    value: 43.28
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_tired_k
    quantity: effect of the number of features k, tired
    kind: F
    value: 33.17
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_tired_wk
    quantity: interaction w x k, tired
    kind: F
    value: 0.77
    df: [9, 240]
    p: n.s.
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {abs: 1.2}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_feminine_w
    quantity: effect of the weight w, feminine
    kind: F
    value: 83.33
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_feminine_k
    quantity: effect of the number of features k, feminine
    kind: F
    value: 39.67
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_feminine_wk
    quantity: interaction w x k, feminine
    kind: F
    value: 0.36
    df: [9, 240]
    p: n.s.
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {abs: 1.2}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_masculine_w
    quantity: effect of the weight w, masculine
    kind: F
    value: 119.71
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_masculine_k
    quantity: effect of the number of features k, masculine
    kind: F
    value: 24.79
    df: [3, 240]
    p: < 0.0001
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {rel: 0.35}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
  - id: t7_5_masculine_wk
    quantity: interaction w x k, masculine
    kind: F
    value: 1.6
    df: [9, 240]
    p: n.s.
    where: {section: 7.6.4, page: 166, item: Table 7.5}
    tolerance: {abs: 1.2}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published (the observer''s effects of w
      and k are set from these F values)'
- number: 8
  title: A unified system for recognition and translation of secondary features
  items:
  - id: fig_8_1
    label: Fig. 8.1
    where: {section: '8.2', page: 182, item: Fig. 8.1}
    caption: Variance of the joint angles captured by the first principal components.
  - id: fig_8_2
    label: Fig. 8.2
    where: {section: '8.2', page: 183, item: Fig. 8.2}
    caption: Frames of two styles in the PC 1-PC 2 and PC 1-PC 8 planes.
  - id: fig_8_3
    label: Fig. 8.3
    where: {section: '8.3', page: 186, item: Fig. 8.3}
    caption: The classification and translation system.
    reproduced: false
    reason: a schematic
  - id: fig_8_4
    label: Fig. 8.4
    where: {section: '8.4', page: 187, item: Fig. 8.4}
    caption: Layout of an RBF network.
    reproduced: false
    reason: a schematic
  - id: fig_8_5
    label: Fig. 8.5
    where: {section: 8.5.1, page: 190, item: Fig. 8.5}
    caption: How K and the distance change a KNN decision.
    reproduced: false
    reason: an illustration on made-up points
  - id: fig_8_6
    label: Fig. 8.6
    where: {section: 8.5.2, page: 192, item: Fig. 8.6}
    caption: How the kernel changes an SVM decision.
    reproduced: false
    reason: an illustration on made-up points
  - id: fig_8_7
    label: Fig. 8.7
    where: {section: '8.6', page: 193, item: Fig. 8.7}
    caption: Learning curves of newrb-style RBF networks (training error against neurons added).
  - id: fig_8_8
    label: Fig. 8.8
    where: {section: '8.6', page: 195, item: Fig. 8.8}
    caption: A held-out neutral trajectory translated towards a style under contrasting network settings.
  - id: fig_8_9
    label: Fig. 8.9
    where: {section: '8.6', page: 196, item: Fig. 8.9}
    caption: HDM05 translations.
    reproduced: false
    reason: frames of Video Clip E
  - id: fig_8_10
    label: Fig. 8.10
    where: {section: '8.6', page: 197, item: Fig. 8.10}
    caption: Carleton translations.
    reproduced: false
    reason: frames of Video Clip E
  - id: table_8_1
    label: Table 8.1
    where: {section: '8.6', page: 194, item: Table 8.1}
    caption: Binary recognition rates (style against neutral) of 1-NN with four distances, SVM with four kernels and the RBF
      network ensembles.
  - id: table_8_2
    label: Table 8.2
    where: {section: '8.6', page: 198, item: Table 8.2}
    caption: Recognition of the RBF translations by 10 raters.
  values:
  - id: f8_1_ours_6
    quantity: variance captured by 6 PCs (the Carleton walks)
    kind: percent
    value: 94.0
    units: '%'
    where: {section: '8.2', page: 182, item: Fig. 8.1}
    tolerance: {abs: 4.0}
    differs: 'other data: {data} instead of the thesis''s recordings'
  - id: f8_1_hdm05_3
    quantity: variance captured by 3 PCs (the HDM05 walks)
    kind: percent
    value: 94.0
    units: '%'
    where: {section: '8.2', page: 182, item: Fig. 8.1}
    tolerance: {abs: 4.0}
    differs: 'other data: {data} instead of the thesis''s recordings'
  - id: f8_1_15
    quantity: variance captured by 15 PCs
    kind: percent
    value: 99.0
    units: '%'
    where: {section: '8.2', page: 182, item: Fig. 8.1}
    tolerance: {abs: 1.5}
    differs: 'other data: {data} instead of the thesis''s recordings'
  - id: t8_1_knn_euclidean_happy
    quantity: KNN Euclidean, happy against neutral
    kind: accuracy
    value: 75.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_euclidean_sad
    quantity: KNN Euclidean, sad against neutral
    kind: accuracy
    value: 81.2
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_euclidean_young
    quantity: KNN Euclidean, young against neutral
    kind: accuracy
    value: 86.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_euclidean_old
    quantity: KNN Euclidean, old against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_euclidean_energetic
    quantity: KNN Euclidean, energetic against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_euclidean_tired
    quantity: KNN Euclidean, tired against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_euclidean_avg
    quantity: KNN Euclidean, mean ± SD over the six themes
    kind: accuracy
    value: 87.1
    sd: 7.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cityblock_happy
    quantity: KNN City block, happy against neutral
    kind: accuracy
    value: 68.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cityblock_sad
    quantity: KNN City block, sad against neutral
    kind: accuracy
    value: 75.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cityblock_young
    quantity: KNN City block, young against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cityblock_old
    quantity: KNN City block, old against neutral
    kind: accuracy
    value: 86.6
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
    erratum: table_8_1_rounding
  - id: t8_1_knn_cityblock_energetic
    quantity: KNN City block, energetic against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cityblock_tired
    quantity: KNN City block, tired against neutral
    kind: accuracy
    value: 100.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cityblock_avg
    quantity: KNN City block, mean ± SD over the six themes
    kind: accuracy
    value: 86.1
    sd: 12.1
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cosine_happy
    quantity: KNN Cosine, happy against neutral
    kind: accuracy
    value: 68.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cosine_sad
    quantity: KNN Cosine, sad against neutral
    kind: accuracy
    value: 75.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cosine_young
    quantity: KNN Cosine, young against neutral
    kind: accuracy
    value: 86.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cosine_old
    quantity: KNN Cosine, old against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cosine_energetic
    quantity: KNN Cosine, energetic against neutral
    kind: accuracy
    value: 86.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cosine_tired
    quantity: KNN Cosine, tired against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_cosine_avg
    quantity: KNN Cosine, mean ± SD over the six themes
    kind: accuracy
    value: 83.9
    sd: 10.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_correlation_happy
    quantity: KNN Correlation, happy against neutral
    kind: accuracy
    value: 68.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_correlation_sad
    quantity: KNN Correlation, sad against neutral
    kind: accuracy
    value: 75.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_correlation_young
    quantity: KNN Correlation, young against neutral
    kind: accuracy
    value: 86.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_correlation_old
    quantity: KNN Correlation, old against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_correlation_energetic
    quantity: KNN Correlation, energetic against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_correlation_tired
    quantity: KNN Correlation, tired against neutral
    kind: accuracy
    value: 100.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_correlation_avg
    quantity: KNN Correlation, mean ± SD over the six themes
    kind: accuracy
    value: 86.2
    sd: 12.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_linear_happy
    quantity: SVM Linear, happy against neutral
    kind: accuracy
    value: 62.5
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_linear_sad
    quantity: SVM Linear, sad against neutral
    kind: accuracy
    value: 62.5
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_linear_young
    quantity: SVM Linear, young against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_linear_old
    quantity: SVM Linear, old against neutral
    kind: accuracy
    value: 80.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_linear_energetic
    quantity: SVM Linear, energetic against neutral
    kind: accuracy
    value: 86.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_linear_tired
    quantity: SVM Linear, tired against neutral
    kind: accuracy
    value: 86.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_linear_avg
    quantity: SVM Linear, mean ± SD over the six themes
    kind: accuracy
    value: 78.6
    sd: 13.2
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_quadratic_happy
    quantity: SVM Quadratic, happy against neutral
    kind: accuracy
    value: 68.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_quadratic_sad
    quantity: SVM Quadratic, sad against neutral
    kind: accuracy
    value: 75.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_quadratic_young
    quantity: SVM Quadratic, young against neutral
    kind: accuracy
    value: 86.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_quadratic_old
    quantity: SVM Quadratic, old against neutral
    kind: accuracy
    value: 100.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_quadratic_energetic
    quantity: SVM Quadratic, energetic against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_quadratic_tired
    quantity: SVM Quadratic, tired against neutral
    kind: accuracy
    value: 86.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_quadratic_avg
    quantity: SVM Quadratic, mean ± SD over the six themes
    kind: accuracy
    value: 85.1
    sd: 11.6
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_cubic_happy
    quantity: SVM Cubic, happy against neutral
    kind: accuracy
    value: 68.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_cubic_sad
    quantity: SVM Cubic, sad against neutral
    kind: accuracy
    value: 68.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_cubic_young
    quantity: SVM Cubic, young against neutral
    kind: accuracy
    value: 80.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_cubic_old
    quantity: SVM Cubic, old against neutral
    kind: accuracy
    value: 100.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_cubic_energetic
    quantity: SVM Cubic, energetic against neutral
    kind: accuracy
    value: 80.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_cubic_tired
    quantity: SVM Cubic, tired against neutral
    kind: accuracy
    value: 80.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_cubic_avg
    quantity: SVM Cubic, mean ± SD over the six themes
    kind: accuracy
    value: 79.6
    sd: 11.4
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_grbf_happy
    quantity: SVM GRBF, happy against neutral
    kind: accuracy
    value: 56.2
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_grbf_sad
    quantity: SVM GRBF, sad against neutral
    kind: accuracy
    value: 50.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_grbf_young
    quantity: SVM GRBF, young against neutral
    kind: accuracy
    value: 80.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_grbf_old
    quantity: SVM GRBF, old against neutral
    kind: accuracy
    value: 60.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_grbf_energetic
    quantity: SVM GRBF, energetic against neutral
    kind: accuracy
    value: 60.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_grbf_tired
    quantity: SVM GRBF, tired against neutral
    kind: accuracy
    value: 60.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_grbf_avg
    quantity: SVM GRBF, mean ± SD over the six themes
    kind: accuracy
    value: 61.0
    sd: 10.1
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_rbfnn_gaussian_happy
    quantity: RBFNN Gaussian, happy against neutral
    kind: accuracy
    value: 87.5
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_rbfnn_gaussian_sad
    quantity: RBFNN Gaussian, sad against neutral
    kind: accuracy
    value: 93.8
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_rbfnn_gaussian_young
    quantity: RBFNN Gaussian, young against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_rbfnn_gaussian_old
    quantity: RBFNN Gaussian, old against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_rbfnn_gaussian_energetic
    quantity: RBFNN Gaussian, energetic against neutral
    kind: accuracy
    value: 100.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_rbfnn_gaussian_tired
    quantity: RBFNN Gaussian, tired against neutral
    kind: accuracy
    value: 93.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_rbfnn_gaussian_avg
    quantity: RBFNN Gaussian, mean ± SD over the six themes
    kind: accuracy
    value: 93.5
    sd: 4.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_family_happy
    quantity: KNN average, happy, mean ± SD over its parameters
    kind: accuracy
    value: 70.3
    sd: 3.2
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_family_sad
    quantity: KNN average, sad, mean ± SD over its parameters
    kind: accuracy
    value: 76.6
    sd: 3.1
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_family_young
    quantity: KNN average, young, mean ± SD over its parameters
    kind: accuracy
    value: 88.3
    sd: 3.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_family_old
    quantity: KNN average, old, mean ± SD over its parameters
    kind: accuracy
    value: 91.6
    sd: 3.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_family_energetic
    quantity: KNN average, energetic, mean ± SD over its parameters
    kind: accuracy
    value: 91.6
    sd: 3.3
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_family_tired
    quantity: KNN average, tired, mean ± SD over its parameters
    kind: accuracy
    value: 96.6
    sd: 3.9
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_knn_family_all
    quantity: KNN average, over its parameters and themes
    kind: accuracy
    value: 85.8
    sd: 10.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_family_happy
    quantity: SVM average, happy, mean ± SD over its parameters
    kind: accuracy
    value: 64.0
    sd: 6.0
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_family_sad
    quantity: SVM average, sad, mean ± SD over its parameters
    kind: accuracy
    value: 64.0
    sd: 10.7
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_family_young
    quantity: SVM average, young, mean ± SD over its parameters
    kind: accuracy
    value: 85.0
    sd: 6.4
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_family_old
    quantity: SVM average, old, mean ± SD over its parameters
    kind: accuracy
    value: 85.0
    sd: 19.1
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_family_energetic
    quantity: SVM average, energetic, mean ± SD over its parameters
    kind: accuracy
    value: 80.0
    sd: 14.4
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_family_tired
    quantity: SVM average, tired, mean ± SD over its parameters
    kind: accuracy
    value: 78.3
    sd: 12.6
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_svm_family_all
    quantity: SVM average, over its parameters and themes
    kind: accuracy
    value: 76.1
    sd: 14.2
    units: '%'
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 10.0}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_anova_knn_objective
    quantity: one-way ANOVA of KNN accuracy over the four distances
    kind: F
    value: 0.1
    df: [3, 20]
    p: n.s.
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 1.0, rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_anova_svm_kernel
    quantity: one-way ANOVA of SVM accuracy over the four kernels
    kind: F
    value: 4.83
    df: [3, 20]
    p: < 0.05
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 1.0, rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_anova_knn_theme
    quantity: one-way ANOVA of KNN accuracy over the six themes
    kind: F
    value: 36.9
    df: [5, 18]
    p: < 0.0001
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 1.0, rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: t8_1_anova_svm_theme
    quantity: one-way ANOVA of SVM accuracy over the six themes
    kind: F
    value: 2.44
    df: [5, 18]
    p: n.s.
    where: {section: '8.6', page: 194, item: Table 8.1}
    tolerance: {abs: 1.0, rel: 0.5}
    differs: 'other data: {data} instead of the thesis''s recordings (other actors and takes); thesis protocol (one cycle
      per class per fold)'
  - id: ch8_raters
    quantity: raters of the translations
    kind: count
    value: 10
    where: {section: '8.5', page: 188, item: text}
    tolerance: {abs: 0.0}
    differs: 'simulated participants: {data}; the thesis''s raters'' noise is not published'
  - id: t8_2_happy_happy
    quantity: translated happy named happy
    kind: proportion
    value: 0.7
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_happy_sad
    quantity: translated happy named sad
    kind: proportion
    value: 0.1
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_happy_neutral
    quantity: translated happy named neutral
    kind: proportion
    value: 0.2
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_sad_happy
    quantity: translated sad named happy
    kind: proportion
    value: 0.0
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_sad_sad
    quantity: translated sad named sad
    kind: proportion
    value: 0.8
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_sad_neutral
    quantity: translated sad named neutral
    kind: proportion
    value: 0.2
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_young_young
    quantity: translated young named young
    kind: proportion
    value: 0.9
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_young_old
    quantity: translated young named old
    kind: proportion
    value: 0.0
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_young_neutral
    quantity: translated young named neutral
    kind: proportion
    value: 0.1
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_old_young
    quantity: translated old named young
    kind: proportion
    value: 0.0
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_old_old
    quantity: translated old named old
    kind: proportion
    value: 1.0
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_old_neutral
    quantity: translated old named neutral
    kind: proportion
    value: 0.0
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_energetic_energetic
    quantity: translated energetic named energetic
    kind: proportion
    value: 0.7
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_energetic_tired
    quantity: translated energetic named tired
    kind: proportion
    value: 0.1
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_energetic_neutral
    quantity: translated energetic named neutral
    kind: proportion
    value: 0.2
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_tired_energetic
    quantity: translated tired named energetic
    kind: proportion
    value: 0.0
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_tired_tired
    quantity: translated tired named tired
    kind: proportion
    value: 0.9
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
  - id: t8_2_tired_neutral
    quantity: translated tired named neutral
    kind: proportion
    value: 0.1
    where: {section: '8.6', page: 198, item: Table 8.2}
    tolerance: {abs: 0.1}
    differs: simulated raters set to the thesis's rates; the translations come from {data}
- number: 9
  title: Towards perceptual validity in animation of motion
  items:
  - id: fig_9_1
    label: Fig. 9.1
    where: {section: 9.3.5, page: 208, item: Fig. 9.1}
    caption: The perceptual validity paradigm.
    reproduced: false
    reason: a conceptual diagram
  - id: fig_9_2
    label: Fig. 9.2
    where: {section: 9.4.1, page: 210, item: Fig. 9.2}
    caption: Mean importance (± SE) of the 18 elements of Table 9.1, experienced and naive raters.
  - id: fig_9_3
    label: Fig. 9.3
    where: {section: 9.4.1, page: 211, item: Fig. 9.3}
    caption: Mean importance (± SE) of the four components, experienced and naive raters.
  - id: fig_9_4
    label: Fig. 9.4
    where: {section: 9.4.2, page: 213, item: Fig. 9.4}
    caption: Frames of the facial stimuli.
    reproduced: false
    reason: frames of iFACE animations, a facial animation tool affectlab does not have
  - id: fig_9_5
    label: Fig. 9.5
    where: {section: 9.4.2, page: 214, item: Fig. 9.5}
    caption: Frames of the walking stimuli.
    reproduced: false
    reason: frames of a video; the case study's walks are built by the questionnaire study type
  - id: fig_9_6
    label: Fig. 9.6
    where: {section: 9.4.2, page: 215, item: Fig. 9.6}
    caption: Mean validity rating (± SE) of the three cases, face and body.
  - id: table_9_1
    label: Table 9.1
    where: {section: 9.3.5, page: 208, item: Table 9.1}
    caption: The 18 elements in four components.
    reproduced: false
    reason: 'the paradigm''s definition, not a result: the questionnaire''s items'
  - id: table_9_2
    label: Table 9.2
    where: {section: 9.5.3, page: 219, item: Table 9.2}
    caption: Disney's principles mapped to the components.
    reproduced: false
    reason: a conceptual mapping
  values:
  - id: f9_2_anova_experienced
    quantity: one-way ANOVA over the 18 elements, experienced raters
    kind: F
    value: 2.42
    df: [17, 197]
    p: < 0.005
    where: {section: 9.4.1, page: 210, item: Fig. 9.2}
    tolerance: {rel: 0.5}
    differs: simulated raters; the element means are set from Fig. 9.2's shape (the thesis prints no element means)
    erratum: ch9_total_df
  - id: f9_2_anova_naive
    quantity: one-way ANOVA over the 18 elements, naive raters
    kind: F
    value: 3.95
    df: [17, 197]
    p: < 0.0001
    where: {section: 9.4.1, page: 210, item: Fig. 9.2}
    tolerance: {rel: 0.5}
    differs: simulated raters; the element means are set from Fig. 9.2's shape (the thesis prints no element means)
    erratum: ch9_total_df
  - id: f9_2_anova_all
    quantity: one-way ANOVA over the 18 elements, all raters
    kind: F
    value: 5.17
    df: [17, 395]
    p: < 0.0001
    where: {section: 9.4.1, page: 210, item: Fig. 9.2}
    tolerance: {rel: 0.5}
    differs: simulated raters; the element means are set from Fig. 9.2's shape (the thesis prints no element means)
    erratum: ch9_total_df
  - id: f9_3_anova_experienced
    quantity: one-way ANOVA over the 4 components, experienced raters
    kind: F
    value: 1.7
    df: [3, 43]
    p: '0.183'
    where: {section: 9.4.1, page: 211, item: Fig. 9.3}
    tolerance: {abs: 1.0, rel: 0.5}
    differs: simulated raters; the element means are set from Fig. 9.2's shape and the components' spread from this F (the thesis prints no means)
    erratum: ch9_total_df
  - id: f9_3_anova_naive
    quantity: one-way ANOVA over the 4 components, naive raters
    kind: F
    value: 2.45
    df: [3, 43]
    p: '0.077'
    where: {section: 9.4.1, page: 211, item: Fig. 9.3}
    tolerance: {abs: 1.0, rel: 0.5}
    differs: simulated raters; the element means are set from Fig. 9.2's shape and the components' spread from this F (the thesis prints no means)
    erratum: ch9_total_df
  - id: f9_3_anova_all
    quantity: one-way ANOVA over the 4 components, all raters
    kind: F
    value: 3.34
    df: [3, 87]
    p: < 0.05
    where: {section: 9.4.1, page: 211, item: Fig. 9.3}
    tolerance: {abs: 1.0, rel: 0.5}
    differs: simulated raters; the element means are set from Fig. 9.2's shape and the components' spread from this F (the thesis prints no means)
    erratum: ch9_total_df
  - id: f9_6_anova_face
    quantity: one-way ANOVA over the three cases, face
    kind: F
    value: 48.9
    df: [2, 66]
    p: < 0.001
    where: {section: 9.4.2, page: 215, item: Fig. 9.6}
    tolerance: {rel: 0.4}
    differs: simulated raters; the case means are set from Fig. 9.6's shape, the published rise and the body's F (the thesis prints no case means); {data}
  - id: f9_6_anova_body
    quantity: one-way ANOVA over the three cases, body
    kind: F
    value: 61.28
    df: [2, 66]
    p: < 0.001
    where: {section: 9.4.2, page: 215, item: Fig. 9.6}
    tolerance: {rel: 0.4}
    differs: simulated raters; the case means are set from Fig. 9.6's shape, the published rise and the body's F (the thesis prints no case means); {data}
  - id: f9_6_body_case3_rise
    quantity: rise of the body's mean validity rating from case 2 to case 3
    kind: percent
    value: 16.0
    units: '%'
    where: {section: 9.5.2, page: 217, item: Fig. 9.6}
    tolerance: {abs: 8.0}
    differs: simulated raters; the case means are set from Fig. 9.6's shape, the published rise and the body's F (the thesis prints no case means); {data}
  - id: ch9_approval
    quantity: experienced raters' approval of the paradigm (of 10)
    kind: mean
    value: 8.3
    sd: 1.5
    where: {section: 9.5.1, page: 216, item: text}
    tolerance: {abs: 0.5}
    differs: simulated raters; the mean is set to the published one, the SD comes out of the rating noise
    erratum: ch9_se_for_sd
  - id: ch9_raters
    quantity: raters of the elements (11 experienced, 11 naive)
    kind: count
    value: 22
    where: {section: 9.4.1, page: 209, item: text}
    tolerance: {abs: 0.0}
    differs: simulated raters
  - id: ch9_case_raters
    quantity: raters of the case study
    kind: count
    value: 23
    where: {section: 9.4.2, page: 212, item: text}
    tolerance: {abs: 0.0}
    differs: simulated raters; the element means are set from Fig. 9.2's shape (the thesis prints no element means)
errata:
- id: table_4_1_bounds
  where: {section: 4.2.3, page: 75, item: Table 4.1}
  printed: a = max(i(λ−δ), (c−i)(λ+δ)) and b = min(i(λ+δ), (c−i)(λ−δ)) bound the positions of boundary i
  corrected: 'the positions reachable from both ends: max(i(λ−δ), m − (c−i)(λ+δ)) to min(i(λ+δ), m − (c−i)(λ−δ)), shifted
    for the longer last segment'
  changes: As printed the interval is empty for most boundaries (both bounds count from the start), so the dynamic programme
    would visit no warp; affectlab's CoTW searches the corrected interval and its tests check it against brute-force enumeration
    of every warp.
- id: table_4_1_terminal
  where: {section: 4.2.3, page: 75, item: Table 4.1}
  printed: line 2 starts the programme with F(c+1, 1) = 0
  corrected: 'F(c+1, m''+1) = 0: after the last segment the path is at the end of the signal, since segments are added at
    growing positions and the trace runs forward from position 1'
  changes: 'None beyond the intent: as printed no path reaches the terminal state.'
- id: eq_4_1_segments
  where: {section: 4.2.1, page: 68, item: text}
  printed: segments θ(1:λ), θ(λ:1+2λ), …, θ(cλ+1:m)
  corrected: 'θ(1:λ), θ(λ+1:2λ), …, θ((c−1)λ+1:m): the segments neither overlap nor leave a c+1-th piece (the remainder joins
    the last, 4.3)'
  changes: None in the results; the implementation cuts c = floor(m/λ) segments with the remainder in the last.
- id: eta_bound
  where: {section: 4.2.1, page: 68, item: text}
  printed: η_i < δ (4.2.1, 4.3) but −δ ≤ η ≤ δ in Table 4.1
  corrected: '|η_i| ≤ δ, as the dynamic programme loops'
  changes: A segment may stretch by the full slack; with a strict bound a slack of 1 would not warp at all.
- id: weights_equation
  where: {section: 4.5.5, page: 95, item: text}
  printed: “the introduced weight parameter (in Eq. 4.8)”
  corrected: the DOF weights are those of Eq. 4.5 (Eq. 4.8 weighs the distortion with v)
  changes: None (a cross-reference).
- id: table_3_reference
  where: {section: 4.5.5, page: 95, item: text}
  printed: “Table 3 presents the average and standard deviations of runtimes”
  corrected: Table 4.3
  changes: None (a cross-reference).
- id: eq_5_2_max
  where: {section: '5.3', page: 113, item: text}
  printed: R(Σ limbs) = max(Σ R(limb), 1) − C
  corrected: 'R(Σ limbs) = min(Σ R(limb), 1) − C: the text caps calculated ratings at an upper bound of 1'
  changes: With max every prediction would be at least 1 − C; the observer model and analysis.additivity.model.model_prediction
    use min, and the capped offsets C are compared with min.
- id: regression_direction
  where: {section: '5.3', page: 112, item: Fig. 5.8}
  printed: Fig. 5.8's lines 0.96x + 0.04 (happy), 1.29x + 0.19 (sad), 0.79x + 0.40 (sad capped), read as perceived against
    calculated
  corrected: 'they are calculated against perceived (x = perceived): only then do they agree with the offsets C (e.g. sad:
    0.29·0.65 + 0.19 ≈ 0.377 at the mean perceived rating 0.65); perceived = 1.29·calculated + 0.19 would need a negative
    mean perceived rating'
  changes: The reproduction compares the thesis's slopes and intercepts with the regression of calculated on perceived; the
    report of the additivity analysis keeps perceived on calculated.
- id: eq_6_24_one_rate
  where: {section: 6.3.2, page: 127, item: text}
  printed: Eq. 6.24 maximises G, a weighted sum over all DOFs, giving one cue rate for the sequence
  corrected: 6.4.2 computes the rate for each joint separately (one common rate puts cues on extremes that belong to the style)
  changes: The cue rate is chosen per DOF by its own correlation; the common rate of Eq. 6.24 serves DOFs the neutral hardly
    moves.
- id: cue_count
  where: {section: 6.3.2, page: 125, item: text}
  printed: r + 1 control points t_0 … t_r (Eq. 6.15), r called the number of cues (Eq. 6.23), r posture segments (Eq. 6.27)
  corrected: 'r counts the intervals between cues: r + 1 cues, r segments, omega = f_s r / m'
  changes: The reported cue rates use r as the number of intervals.
- id: fig_6_2_range
  where: {section: 6.3.2, page: 128, item: Fig. 6.2}
  printed: optima “usually between 3 to 8 Hz” (Fig. 6.2) but “ω = 2 to 8 Hz” (6.4.2)
  corrected: a range of about 2 to 8 Hz (both statements describe the same optima)
  changes: None; the cue rates searched run from 2 Hz upwards.
- id: table_6_3_index_9
  where: {section: 6.4.1, page: 135, item: Table 6.3}
  printed: Table 6.3 lists input 9, a neutral jump (1.00), but no other neutral input
  corrected: input 9 is a neutral reference (its ratio to itself is 1 by definition); the stylistic jumps are 10 and 11
  changes: Input 9 is not counted as a reproducible style.
- id: table_7_3_tired
  where: {section: 7.6.3, page: 160, item: Table 7.3}
  printed: 'tired: 22.9% movement and 87.1% posture (110% in all)'
  corrected: one of the two is 10 points off (12.9% movement or 77.1% posture); both readings keep tired the theme with the
    largest posture share, so the text does not tell which
  changes: Both printed values are compared as they are; the reproduced shares add up to 100%, so at most one of the two can
    agree.
- id: shape_types_text
  where: {section: 7.6.3, page: 159, item: text}
  printed: movement features “(type 2, type 3, and type 3)”
  corrected: types 2, 3 and 4
  changes: motion_core.style.posture_movement_share counts types 2-4 as movement.
- id: fig_7_13_14_swapped
  where: {section: 7.6.5, page: 167, item: text}
  printed: “illustrated in Video Clip D and Figure 7.14” (the frames) and “The results are presented in Figure 7.13” (the
    ratings)
  corrected: the frames are Fig. 7.13 and the ratings Fig. 7.14, as the captions say
  changes: None (cross-references).
- id: eq_5_9_reference
  where: {section: 7.6.4, page: 163, item: text}
  printed: “The weight parameter w from Eq. 5.9”
  corrected: Eq. 6.9 (chapter 5 has two equations)
  changes: None (a cross-reference).
- id: eq_6_3_reference
  where: {section: 7.5.2, page: 153, item: text}
  printed: “Based on Eq. 6.3, the feature set created by participant i …”
  corrected: Eq. 7.3, the RBF parameter matrix
  changes: None (a cross-reference).
- id: fig_7_5_themes
  where: {section: '7.3', page: 149, item: Fig. 7.5}
  printed: 'Fig. 7.5''s caption: “15 happy, sad, young, old, energetic, and tired walking sequences”'
  corrected: the text and Table 7.1 use happy, sad, energetic, tired, feminine and masculine
  changes: Fig. 7.5 is reproduced for Table 7.1's six themes.
- id: eq_8_2_8_4_transposed
  where: {section: '8.2', page: 181, item: text}
  printed: covariance Γ = D̂ D̂ᵀ (Eq. 8.2) and projection X = Qᵀ D (Eq. 8.4) for D of m frames by n DOFs
  corrected: the DOF covariance is D̂ᵀ D̂ / (m − 1), an n × n matrix, and the projection X = D̂ Q; as printed the product
    is m × m and the projection does not conform
  changes: One PCA is fitted on the stacked frames of all cycles, so every cycle lies in one PC space (Fig. 8.2).
- id: eq_8_11_least_squares
  where: {section: '8.4', page: 188, item: text}
  printed: min ‖Ψ_target − α Ψ_input‖ with α = (Ψ_inputᵀ Ψ_input)⁻¹ Ψ_inputᵀ Ψ_target
  corrected: the output weights (and a bias) solve least squares on the neurons' outputs for the inputs, not on the raw inputs,
    as MATLAB's newrb does; the printed solution also belongs to Ψ_input α, not α Ψ_input
  changes: motion_core.recognition.RBFNetwork solves for the weights on its neurons' outputs.
- id: eq_8_14_cosine
  where: {section: 8.5.1, page: 189, item: text}
  printed: d_cosine = θ_tr·θ_te / (Σθ_tr Σθ_te), called a distance
  corrected: '1 − θ_tr·θ_te / (‖θ_tr‖ ‖θ_te‖): the denominator takes norms, and a distance grows as vectors differ'
  changes: The cosine 1-NN baseline uses scikit-learn's cosine distance, and the correlation one 1 − rho (Eq. 8.15 prints
    the correlation, also a similarity).
- id: table_8_1_rounding
  where: {section: '8.6', page: 194, item: Table 8.1}
  printed: 'KNN city block, old: 86.6% (elsewhere 13 of 15 prints 86.7%)'
  corrected: 86.7%
  changes: None beyond a rounding of 0.1 point.
- id: section_5_reference
  where: {section: '8.6', page: 197, item: text}
  printed: “Based on the description in Section 5, user evaluation …”
  corrected: Section 8.5
  changes: None (a cross-reference).
- id: ch9_total_df
  where: {section: 9.4.1, page: 210, item: text}
  printed: F(17,197) for 11 raters x 18 elements, F(17,395) for 22 x 18, F(3,43) for 11 x 4 components and F(3,87) for 22
    x 4
  corrected: 'the second df is the within-groups df: F(17,180), F(17,378), F(3,40) and F(3,84); the printed ones are the total
    df (N − 1)'
  changes: 'The F values can be compared as they are, the df and so the p-values cannot: the analysis reports the within-groups
    df beside the printed total df.'
- id: ch9_se_for_sd
  where: {section: 9.4.1, page: 209, item: text}
  printed: ages as “M = 25.8 and SE = 4.2” (the same figures are an SD in 7.5.1), approval “8.3/10 with SE = 1.5”
  corrected: an SD (an SE of 4.2 years over 11 people would mean an SD near 14)
  changes: The approval's spread is compared as an SD.
