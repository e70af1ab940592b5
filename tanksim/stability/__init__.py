"""The tanker stability study (``tanksim rollover``): how much a liquid, in a given tank shape and fill,
lowers a tanker's rollover threshold and raises its load transfer, and what compartments and baffles change
in a stop.

:mod:`.cases` (one run and the tanks compared), :mod:`.plan` (what runs, full and quick),
:mod:`.analysis` (the findings from the runs' metrics), :mod:`.braking` (the compartments-and-baffles
study's tanks and measures), :mod:`.traces` (the units' traces seen from above), :mod:`.report` (REPORT.md
and figures, with :mod:`.report_lanes`, :mod:`.report_paths` and :mod:`.report_braking`), :mod:`.runner`
(running the cases through the sweep executor, with the recordings).
"""
