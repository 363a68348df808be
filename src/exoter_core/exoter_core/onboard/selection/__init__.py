"""Onboard selection: the best-locomotion-mode table, the online mode selector (Eq. 23), its
progress watch and the measured switch costs it weighs."""
