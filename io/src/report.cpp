// report.cpp: JSON / CSV / table rendering of core results (owned by the CLI work).
