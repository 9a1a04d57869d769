# SPDX-License-Identifier: BSD-3-Clause
# Stand-in for the R package 'pool' (not packaged in Debian 12). Planner Arena calls
# dbPool(RSQLite::SQLite(), dbname = ...) and poolClose(); one DBI connection serves, because
# the app then only runs queries on it (DBI generics dispatch on the connection itself).

# Open one DBI connection where 'pool' would open a pool of them.
dbPool <- function(drv, ...) {
    DBI::dbConnect(drv, ...)
}

# Close the connection that dbPool() opened.
poolClose <- function(pool) {
    DBI::dbDisconnect(pool)
}
