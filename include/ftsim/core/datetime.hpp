#pragma once
// UTC date-times as seconds since 1970-01-01T00:00:00Z (a double: exact to the microsecond for
// any date of interest). Used by the time axes of meshes and tide gauges and by a scenario's
// start time. No time zones other than UTC ("Z" or "+00:00" accepted, nothing else).
#include <string>

#include "ftsim/core/error.hpp"

namespace ftsim {

/// Days from 1970-01-01 to the civil date (proleptic Gregorian).
long days_from_civil(long y, unsigned m, unsigned d);
/// Seconds since the epoch for a civil date and time (UTC); InputError at `where` for a date that
/// does not exist (month 13, 30 February, 25:00, ...).
double utc_seconds(long year, int month, int day, int hour, int minute, double second,
                   const SourceLocation& where = {});
/// Parse "YYYY-MM-DD[T| ]hh:mm[:ss[.fff]][Z|+00:00]" or "YYYY-MM-DD" or "YYYYMMDDhhmm".
double parse_utc(const std::string& text, const SourceLocation& where = {});
/// "YYYY-MM-DDThh:mm:ssZ" (seconds rounded to the nearest whole second).
std::string format_utc(double seconds);
/// CF units "<unit> since <date-time>" -> (seconds per unit, epoch seconds of the reference).
/// InputError at `where` for anything else.
std::pair<double, double> parse_cf_time_units(const std::string& units,
                                              const SourceLocation& where = {});

}  // namespace ftsim
