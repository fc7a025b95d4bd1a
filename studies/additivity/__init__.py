"""The additivity study of Etemad (2014), chapter 5: average walks, limb substitution,
sessions and the analysis of perceived affect from single and multiple limbs."""
