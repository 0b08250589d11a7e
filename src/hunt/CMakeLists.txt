dynalist_module(hunt dynalist_json dynalist_io Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
