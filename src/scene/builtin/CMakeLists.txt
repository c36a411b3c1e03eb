# (empty until its first library lands)
