#include "perigee/tradeoff.h"
