// session.cpp: .perigee session files (owned by the GUI work).
