#include "perigee/copps.h"
