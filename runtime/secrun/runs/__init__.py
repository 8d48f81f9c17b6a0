"""The run layer: what runs a piece of work in the simulated world, between it (:mod:`secrun.sim`) and the
report (:mod:`secrun.report`).

One session runs every kind of work (:mod:`.session`): a single action is a task of one step, a task its
steps one after another in one world; each step binds the roles anew, gets its faults and hooks, and ends
in an outcome. On it: a run of one action in its scene (:mod:`.action`), a task (:mod:`.task`), an
episode of a batch as a plain record (:mod:`.episode`), the engines that run episodes in processes or on a
Dask scheduler (:mod:`.engines`), batches (:mod:`.batch`) and an action's generated fault suite
(:mod:`.suites`), whose cases run on the same engines as a batch's episodes.

Submodules are imported on use: importing this package loads no physics.
"""
