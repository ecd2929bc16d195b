#include "perigee/solver.h"
