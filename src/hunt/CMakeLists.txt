dynalist_module(hunt dynalist_json nlohmann_json::nlohmann_json Threads::Threads)
