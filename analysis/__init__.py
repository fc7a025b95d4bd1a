"""Analysis: from session data files to tables, figures and reports.

Will hold readers of the BIDS-style behavioural files that sessions write, the
normalisation, ANOVA, regression and additivity-offset models of Etemad (2014,
chapter 5), and the figures that reproduce the thesis's results. It reads files only and
never imports the study runner or PsychoPy.
"""
