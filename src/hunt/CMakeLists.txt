dynalist_module(hunt dynalist_json dynalist_io nlohmann_json::nlohmann_json Threads::Threads)
