# Shared by the additivity reference scripts: read a ratings CSV (participant_id, class,
# condition, rating) and add Eq. 5.1 of Etemad (2014), per participant and class
# (R - min) / (max - min), as the column `normalized`.
read_normalized <- function(path) {
  ratings <- read.csv(path, stringsAsFactors = FALSE)
  key <- paste(ratings$participant_id, ratings$class)
  lo <- ave(ratings$rating, key, FUN = min)
  hi <- ave(ratings$rating, key, FUN = max)
  ratings$normalized <- (ratings$rating - lo) / (hi - lo)
  ratings
}
