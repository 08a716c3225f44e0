"""Vehicle-level studies: the system optimization of chapter 4 and the studies of chapter 5."""
