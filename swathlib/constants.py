"""Physical constants and unit conversions used throughout swathlib (SI units)."""

#: Mass density of sea water, kg/m^3, as printed in the report (text under eq. 17).
#: 1031.9 kg/m^3 is 2.002 slug/ft^3, so the report probably converted from English units.
RHO = 1031.9

#: Acceleration due to gravity, m/s^2. The report does not print g; the standard value is assumed.
G = 9.80665

#: One knot in m/s (international nautical mile of 1852 m per hour).
KNOT = 1852.0 / 3600.0

#: One degree in radians.
DEG = 3.141592653589793 / 180.0
