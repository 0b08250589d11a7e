dynalist_module(diag)
