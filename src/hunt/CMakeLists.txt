dynalist_module(hunt dynalist_json dynalist_io dynalist_continuation Boost::headers
                nlohmann_json::nlohmann_json Threads::Threads)
