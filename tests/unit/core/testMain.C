#include "slurryTestMain.H"
