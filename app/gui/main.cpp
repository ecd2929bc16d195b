#include "perigee/widgets/application.h"

int main(int argc, char** argv)
{
    return perigee::widgets::runWorkbench(argc, argv, PERIGEE_VERSION);
}
