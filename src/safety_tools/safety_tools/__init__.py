"""Tools beside the running graph: `hrrt bag record|play|info` and `hrrt operator`."""
