"""The figures: the gait (Figs. 7-8), the mode campaign (Figs. 9-12), the slip campaign
(Figs. 13-14), a traverse."""
