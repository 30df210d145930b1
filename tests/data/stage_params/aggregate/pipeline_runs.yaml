# A valid `aggregate` step (test_task_keys): the fan-in form of a pipeline, every key set.
runs: {from: crossing}
vehicle: truck-13dof
critical_fraction: 0.9
