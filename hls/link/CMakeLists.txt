# hls/link: the serial link's protocol (protocol.hpp), CRC-16 (crc16.hpp), payload packing
# (wire.hpp), host framing (frame.hpp) and the cycle models of the board's frame decoder and
# encoder (frame_rx_model.hpp, frame_tx_model.hpp). Headers are included as "link/..." relative
# to hls/. README.md documents the byte layout for users.
add_library(tva_hls_link STATIC wire.cpp response.cpp frame.cpp)
target_include_directories(tva_hls_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The UART's character format and setting range (uart/uart_format.hpp) are named in protocol.hpp.
target_link_libraries(tva_hls_link PUBLIC tva_hls_alloc tva_hls_uart PRIVATE tva_warnings)
