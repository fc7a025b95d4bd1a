# Reference values for the additivity study's mixed models, computed with lme4 (Debian's
# r-cran-lme4), independently of affectlab's Python code (statsmodels MixedLM).
#
#   Rscript tests/reference/additivity_lme4.R tests/data/additivity_mixed_ratings.csv \
#       tests/reference/additivity_lme4.csv
#
# Input: participant_id, class, condition (neutral, full or regions such as HT), rating;
# tests/data/additivity_mixed_ratings.csv is 25 simulated participants
# (studies.additivity.simulate.simulate_ratings, default ObserverModel, 14 limb
# conditions, numpy seed 1), a file on which statsmodels' default fit does not converge.
# Output: class, structure, model, quantity, value (long): per class, random-effects
# structure and model (condition, intercept only), the ML log-likelihood, whether lme4
# calls the fit singular, and the fixed effects (treatment coding, first level A, as
# patsy's C(condition)).
suppressPackageStartupMessages(library(lme4))
args <- commandArgs(trailingOnly = TRUE)
# the ratings with Eq. 5.1's normalized column (normalized_ratings.R, beside this script)
script <- sub("^--file=", "", grep("^--file=", commandArgs(trailingOnly = FALSE), value = TRUE))
source(file.path(dirname(normalizePath(script)), "normalized_ratings.R"))
ratings <- read_normalized(args[1])
ratings$n_limbs <- nchar(ratings$condition)

structures <- list(
  "correlated" = "(1 + n_limbs | participant_id)",
  "uncorrelated" = "(1 + n_limbs || participant_id)",
  "intercept only" = "(1 | participant_id)")
models <- list("condition" = "normalized ~ factor(condition)", "intercept only" = "normalized ~ 1")

rows <- list()
put <- function(cls, structure, model, quantity, value) {
  rows[[length(rows) + 1]] <<- data.frame(class = cls, structure = structure, model = model,
                                          quantity = quantity, value = value)
}
for (cls in sort(unique(ratings$class))) {
  d <- ratings[ratings$class == cls & !(ratings$condition %in% c("neutral", "full")), ]
  for (s in names(structures)) {
    for (m in names(models)) {
      fit <- suppressMessages(suppressWarnings(
        lmer(as.formula(paste(models[[m]], "+", structures[[s]])), data = d, REML = FALSE)))
      put(cls, s, m, "logLik", as.numeric(logLik(fit)))
      put(cls, s, m, "singular", as.numeric(isSingular(fit)))
      fe <- fixef(fit)
      for (name in names(fe)) {
        # statsmodels' names: Intercept, C(condition)[T.AL], ...
        sm <- if (name == "(Intercept)") "Intercept" else sub("^factor\\(condition\\)(.+)$", "C(condition)[T.\\1]", name)
        put(cls, s, m, sm, fe[[name]])
      }
    }
  }
}
out <- do.call(rbind, rows)
write.csv(out, args[2], row.names = FALSE)
