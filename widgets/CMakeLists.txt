# perigee::widgets (see the GUI work)
