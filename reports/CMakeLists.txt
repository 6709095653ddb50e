# cases register their ctest entries here
