dynalist_module(io)
