"""The style-feature studies of Etemad (2014), chapters 6-7: translated styles (recognition) and synthesised and inverted styles (ratings)."""
