dynalist_module(model)
