# perigee GUI (see the GUI work)
