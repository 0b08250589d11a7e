dynalist_module(namelist dynalist_card Boost::headers)
