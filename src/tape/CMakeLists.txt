dynalist_module(tape dynalist_numeric dynalist_io Boost::headers)
