# planner tests are registered here
