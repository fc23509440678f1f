"""Batch work on Dask: many morphs, one line of a JOBS file each, run on a Dask cluster
(a local one by default, any by address).

- :mod:`.jobs` reads a JOBS file (JSON lines) into :class:`~.jobs.Job` records;
- :mod:`.manifest` writes and reads ``OUTDIR/manifest.jsonl`` (one record per finished job);
- :mod:`.run` sends the jobs to the cluster and writes the manifest as they finish.

``vecblend.batch.run(jobs, outdir, client=None)`` is the library entry; ``vecblend batch``
the command. Dask is imported only here.
"""

from __future__ import annotations

from .jobs import Job, JobError, read_jobs
from .manifest import Record
from .run import run, run_file

__all__ = ["Job", "JobError", "Record", "read_jobs", "run", "run_file"]
