# One grid cell: x east (column), y north (row counted from the south edge).
int32 x
int32 y
