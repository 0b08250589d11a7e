dynalist_module(hunt dynalist_json Threads::Threads)
