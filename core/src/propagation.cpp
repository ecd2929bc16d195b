#include "perigee/propagation.h"
