"""Running a generation job: the CLI's plan/resume/dispatch loop, the run directory, local and Ray
executors, the long-lived render worker, drapes prefetched in a side process, fault hooks."""
