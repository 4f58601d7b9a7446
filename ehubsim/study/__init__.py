"""Studies: a study file (:mod:`.spec`), the evaluation of one cell (:mod:`.evaluate`), running
them all on Dask or serially (:mod:`.execute`), and the tables, plots and report
(:mod:`.report`)."""

from .execute import StudyRun, run_study
from .spec import Cell, Study, load_study

__all__ = ["Cell", "Study", "StudyRun", "load_study", "run_study"]
