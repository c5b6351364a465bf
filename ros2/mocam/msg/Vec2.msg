# A point or vector in the world frame (the scenario's single fixed planar frame); the field
# using it states the unit.

float64 x  # world x component (unit of the using field)
float64 y  # world y component (unit of the using field)
