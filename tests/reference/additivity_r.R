# Reference values for the additivity analysis, computed with base R only (Debian's
# r-base-core; no CRAN packages), independently of affectlab's Python code.
#
#   Rscript tests/reference/additivity_r.R tests/data/additivity_reference_ratings.csv \
#       tests/reference/additivity_r.csv
#
# Input: participant_id, class, condition (neutral, full or regions such as HT), rating.
# Output: class, quantity, value (long), one row per number pinned in the tests.
args <- commandArgs(trailingOnly = TRUE)
# the ratings with Eq. 5.1's normalized column (normalized_ratings.R, beside this script)
script <- sub("^--file=", "", grep("^--file=", commandArgs(trailingOnly = FALSE), value = TRUE))
source(file.path(dirname(normalizePath(script)), "normalized_ratings.R"))
ratings <- read_normalized(args[1])

rows <- list()
put <- function(cls, quantity, value) {
  rows[[length(rows) + 1]] <<- data.frame(class = cls, quantity = quantity, value = value)
}

for (cls in sort(unique(ratings$class))) {
  d <- ratings[ratings$class == cls & !(ratings$condition %in% c("neutral", "full")), ]
  # the thesis's one-way ANOVA over the limb conditions, ratings independent
  fit <- aov(normalized ~ factor(condition), data = d)
  tab <- summary(fit)[[1]]
  put(cls, "anova_F", tab[1, "F value"])
  put(cls, "anova_df1", tab[1, "Df"])
  put(cls, "anova_df2", tab[2, "Df"])
  put(cls, "anova_p", tab[1, "Pr(>F)"])

  # calculated (sum of single-region means) against perceived multi-region means
  means <- tapply(d$normalized, d$condition, mean)
  single <- means[nchar(names(means)) == 1]
  multi <- names(means)[nchar(names(means)) >= 2]
  predicted <- sapply(multi, function(c) sum(single[strsplit(c, "")[[1]]]))
  perceived <- means[multi]

  ct <- cor.test(predicted, perceived)          # Pearson; CI by Fisher's z
  put(cls, "rho", unname(ct$estimate))
  put(cls, "rho_ci_low", ct$conf.int[1])
  put(cls, "rho_ci_high", ct$conf.int[2])
  put(cls, "rho_p", ct$p.value)

  reg <- lm(perceived ~ predicted)
  ci <- confint(reg)
  put(cls, "intercept", unname(coef(reg)[1]))
  put(cls, "intercept_ci_low", ci[1, 1])
  put(cls, "intercept_ci_high", ci[1, 2])
  put(cls, "slope", unname(coef(reg)[2]))
  put(cls, "slope_ci_low", ci[2, 1])
  put(cls, "slope_ci_high", ci[2, 2])

  # the offset C over conditions, with its t interval
  tt <- t.test(predicted - perceived)
  put(cls, "C", unname(tt$estimate))
  put(cls, "C_ci_low", tt$conf.int[1])
  put(cls, "C_ci_high", tt$conf.int[2])

  # each participant's own offset, averaged over the multi-region conditions
  own <- sapply(split(d, d$participant_id), function(p) {
    r <- setNames(p$normalized, p$condition)
    mean(sapply(multi, function(c) sum(r[strsplit(c, "")[[1]]]) - r[[c]]))
  })
  tp <- t.test(own)
  put(cls, "C_participants", unname(tp$estimate))
  put(cls, "C_participants_ci_low", tp$conf.int[1])
  put(cls, "C_participants_ci_high", tp$conf.int[2])
}

out <- do.call(rbind, rows)
write.csv(out, args[2], row.names = FALSE)
