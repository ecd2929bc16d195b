#include "perigee/optimum.h"
